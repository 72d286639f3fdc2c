// Test inputs written independently of the code under test: NRRD files as a plain text header plus raw
// bytes, NIfTI-1 and NIfTI-2 files by assembling the header field by field, values in either byte order.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/files.h"
#include "util/error.h"

namespace pvtc::io::test {

// Appends v in the given byte order.
template <typename T>
void put(std::vector<uint8_t>& out, T v, bool big_endian = false) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // this host is little-endian (x86-64); checked in the tests
  if (big_endian)
    for (size_t i = 0; i < sizeof(T); ++i) out.push_back(b[sizeof(T) - 1 - i]);
  else
    out.insert(out.end(), b, b + sizeof(T));
}

template <typename T>
std::vector<uint8_t> bytes_of(const std::vector<T>& values, bool big_endian = false) {
  std::vector<uint8_t> out;
  for (T v : values) put(out, v, big_endian);
  return out;
}

inline void write_text_and_bytes(const std::filesystem::path& p, const std::string& text,
                                 const std::vector<uint8_t>& bytes) {
  std::vector<uint8_t> all(text.begin(), text.end());
  all.insert(all.end(), bytes.begin(), bytes.end());
  pvtc::test::write_bytes(p, all);
}

// The fields of a NIfTI-1 header the importer reads.
struct NiftiFields {
  int16_t dim[8] = {3, 1, 1, 1, 1, 1, 1, 1};
  int16_t datatype = 2;  // DT_UINT8
  int16_t bitpix = 8;
  float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  float scl_slope = 0, scl_inter = 0;
  float cal_max = 0, cal_min = 0;
};

// A single-file NIfTI-1 (.nii): 348-byte header, 4 bytes of empty extension flags, data at offset 352.
inline std::vector<uint8_t> nifti1_file(const NiftiFields& f, const std::vector<uint8_t>& data,
                                        bool big_endian = false) {
  std::vector<uint8_t> h;
  auto at = [&](size_t offset) {
    if (h.size() < offset) h.resize(offset, 0);
  };
  put<int32_t>(h, 348, big_endian);  // sizeof_hdr
  at(40);
  for (int16_t d : f.dim) put<int16_t>(h, d, big_endian);
  at(70);
  put<int16_t>(h, f.datatype, big_endian);
  put<int16_t>(h, f.bitpix, big_endian);
  at(76);
  for (float p : f.pixdim) put<float>(h, p, big_endian);
  put<float>(h, 352.0f, big_endian);  // vox_offset at byte 108
  put<float>(h, f.scl_slope, big_endian);
  put<float>(h, f.scl_inter, big_endian);
  at(124);
  put<float>(h, f.cal_max, big_endian);
  put<float>(h, f.cal_min, big_endian);
  at(344);
  h.insert(h.end(), {'n', '+', '1', '\0'});
  h.insert(h.end(), {0, 0, 0, 0});  // no extensions
  h.insert(h.end(), data.begin(), data.end());
  return h;
}

// A single-file NIfTI-2 (.nii), little-endian: 540-byte header with 64-bit dims, 4 bytes of empty
// extension flags, data at offset 544; uint8 voxels, unit spacing, unscaled.
inline std::vector<uint8_t> nifti2_uint8_file(const int64_t (&dim)[8], const std::vector<uint8_t>& data) {
  std::vector<uint8_t> h;
  put<int32_t>(h, 540);  // sizeof_hdr
  h.insert(h.end(), {'n', '+', '2', '\0', '\r', '\n', 0x1a, '\n'});
  put<int16_t>(h, 2);                               // datatype DT_UINT8, at byte 12
  put<int16_t>(h, 8);                               // bitpix
  for (int64_t d : dim) put<int64_t>(h, d);         // at byte 16
  h.resize(104, 0);                                 // intent_p1..3
  for (int i = 0; i < 8; ++i) put<double>(h, 1.0);  // pixdim
  put<int64_t>(h, 544);                             // vox_offset at byte 168
  h.resize(540, 0);                                 // scl_slope = scl_inter = 0 (unscaled), the rest unused here
  h.insert(h.end(), {0, 0, 0, 0});
  h.insert(h.end(), data.begin(), data.end());
  return h;
}

// The message of the FileError that f() throws ("" if it throws none; other exceptions propagate).
template <typename F>
std::string file_error_of(F&& f) {
  try {
    f();
  } catch (const pvtc::FileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pvtc::io::test
