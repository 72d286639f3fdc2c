// Headerless raw files: the layout comes from the caller; the file's length must match it exactly, so
// a wrong size, type or step count is caught instead of read as garbage.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "io/readers.h"
#include "io/voxel_convert.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::io {

Loaded read_raw(const std::filesystem::path& path, const RawLayout& layout, const Progress& progress) {
  const Extent3 e = layout.extent;
  if (e.x == 0 || e.y == 0 || e.z == 0) throw FileError(path, "the raw size " + e.to_string() + " is empty");
  if (layout.steps == 0) throw FileError(path, "a raw file needs at least one step");
  check_step_count(path, layout.steps);
  const size_t vb = voxel_bytes(layout.type);
  auto step_bytes = checked_product(e.x, e.y, e.z, vb);
  auto data_bytes = step_bytes ? checked_mul(*step_bytes, layout.steps) : std::nullopt;
  auto expected = data_bytes ? checked_add(*data_bytes, layout.header_bytes) : std::nullopt;
  const std::string described = e.to_string() + " " + std::string(to_string(layout.type)) + " x " +
                                std::to_string(layout.steps) + " step(s) + " + std::to_string(layout.header_bytes) +
                                " header bytes";
  if (!expected) throw FileError(path, "the raw layout " + described + " is too large");

  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a directory, not a raw file");
  uint64_t found = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "cannot read: " + ec.message());
  if (found != *expected)
    throw FileError(path, "the raw layout " + described + " needs " + std::to_string(*expected) +
                              " bytes, the file holds " + std::to_string(found));

  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  if (layout.header_bytes > 0 && fseeko(f.get(), off_t(layout.header_bytes), SEEK_SET) != 0)
    throw FileError(path, std::string("cannot skip the header: ") + std::strerror(errno));

  Loaded out;
  FloatAnimation& a = out.data;
  a.extent = e;
  a.spacing = layout.spacing;
  a.source_type = layout.type;
  a.steps.resize(layout.steps);
  std::vector<uint8_t> buffer(*step_bytes);
  for (uint32_t t = 0; t < layout.steps; ++t) {
    if (std::fread(buffer.data(), 1, buffer.size(), f.get()) != buffer.size())
      throw FileError(path, "read failed in step " + std::to_string(t) + ": " +
                                (std::ferror(f.get()) ? std::strerror(errno) : "unexpected end of file"));
    a.steps[t].resize(e.voxels());
    convert_to_float(buffer.data(), layout.type, layout.big_endian, e.voxels(), a.steps[t].data());
    report(progress, "reading", t + 1, layout.steps);
  }
  return out;
}

}  // namespace pvtc::io
