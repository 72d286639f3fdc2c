// Telling the input formats apart: by content first (magic numbers cannot lie about the kind of file),
// then by name; a raw layout given by the caller means "read it as raw".
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "io/readers.h"
#include "util/endian.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower((unsigned char)c));
  return s;
}

uint32_t load_be32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

}  // namespace

bool is_zarr_store(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) &&
         (std::filesystem::exists(path / ".zgroup", ec) || std::filesystem::exists(path / ".zarray", ec));
}

uint64_t directory_bytes(const std::filesystem::path& dir) {
  uint64_t bytes = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec)) bytes += it->file_size(ec);
  return bytes;
}

InputKind detect_input(const std::filesystem::path& path, const LoadOptions& opt) {
  std::error_code ec;
  if (is_zarr_store(path)) return InputKind::NetCdf;
  if (std::filesystem::is_directory(path, ec)) return InputKind::Sequence;
  if (!std::filesystem::exists(path, ec)) {
    if (is_sequence_pattern(path)) return InputKind::Sequence;
    throw FileError(path, "no such file or directory");
  }
  if (opt.raw) return InputKind::Raw;

  uint8_t head[352] = {};
  size_t got = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    got = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
  } else {
    throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  }
  const std::string name = lower(path.filename().string());
  if (got >= 7 && std::memcmp(head, "NRRD000", 7) == 0) return InputKind::Nrrd;
  if (got >= 4 && std::memcmp(head, "PVTC", 4) == 0) return InputKind::Container;
  // NetCDF-3: "CDF" and the version (1 classic, 2 64-bit offset, 5 CDF-5); HDF5 (and so netCDF-4): its
  // 8-byte signature at the start (files with a user block before it are not recognised).
  if (got >= 4 && std::memcmp(head, "CDF", 3) == 0 && (head[3] == 1 || head[3] == 2 || head[3] == 5))
    return InputKind::NetCdf;
  if (got >= 8 && std::memcmp(head, "\x89HDF\r\n\x1a\n", 8) == 0) return InputKind::Hdf5;
  // DICOM Part 10: a 128-byte preamble, then "DICM".
  if (got >= 132 && std::memcmp(head + 128, "DICM", 4) == 0) return InputKind::Dicom;
  // OpenVDB: its magic number 0x56444220 ("VDB ") as a little-endian 64-bit integer.
  if (got >= 8 && std::memcmp(head, "\x20\x42\x44\x56\0\0\0\0", 8) == 0) return InputKind::Vdb;
  if (got >= 2 && head[0] == 0x1f && head[1] == 0x8b) {
    if (ends_with(name, ".nii.gz")) return InputKind::Nifti;
    throw FileError(path, "a gzip-compressed file; of compressed inputs only NIfTI (.nii.gz) is read");
  }
  bool nifti1 = got >= 348 && (load_le32(head) == 348 || load_be32(head) == 348) &&
                (std::memcmp(head + 344, "n+1", 4) == 0 || std::memcmp(head + 344, "ni1", 4) == 0);
  bool nifti2 = got >= 8 && (load_le32(head) == 540 || load_be32(head) == 540) &&
                (std::memcmp(head + 4, "n+2", 4) == 0 || std::memcmp(head + 4, "ni2", 4) == 0);
  if (nifti1 || nifti2) return InputKind::Nifti;

  if (ends_with(name, ".nrrd") || ends_with(name, ".nhdr")) return InputKind::Nrrd;
  if (ends_with(name, ".nii") || ends_with(name, ".hdr")) return InputKind::Nifti;
  if (ends_with(name, ".pvtc")) return InputKind::Container;
  if (ends_with(name, ".dcm")) throw FileError(path, "not a DICOM file (no 'DICM' after the 128-byte preamble)");
  if (ends_with(name, ".vdb")) throw FileError(path, "not an OpenVDB file (no OpenVDB magic number at its start)");
  if (ends_with(name, ".nc") || ends_with(name, ".nc4") || ends_with(name, ".cdf"))
    throw FileError(path, "not a NetCDF file (neither the netCDF-3 'CDF' nor the HDF5 signature)");
  if (ends_with(name, ".h5") || ends_with(name, ".hdf5") || ends_with(name, ".he5"))
    throw FileError(path, "not an HDF5 file (no HDF5 signature at its start)");
  if (ends_with(name, ".raw"))
    throw UsageError(path.string() + ": a headerless raw file; give its layout (--raw-size, --raw-type, ...)");
  throw FileError(path,
                  "not a recognised format (NRRD, NIfTI-1, NetCDF, HDF5, OpenVDB, DICOM, PVTC container); for a "
                  "headerless raw file "
                  "give its layout (--raw-size, --raw-type, ...)");
}

}  // namespace pvtc::io
