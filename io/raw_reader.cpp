// Headerless raw files: the layout comes from the caller; the file's length must match it exactly, so
// a wrong size, type or step count is caught instead of read as garbage (raw_steps(), io/step_reader.cpp).

#include <string>

#include "io/readers.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::io {

std::unique_ptr<StepReader> raw_steps(const std::filesystem::path& path, const RawLayout& layout) {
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
  StepLayout l{e, layout.spacing, layout.type, layout.steps, std::nullopt, std::nullopt, {}};
  return file_steps(path, l, layout.type, layout.big_endian, layout.header_bytes);
}

Loaded read_raw(const std::filesystem::path& path, const RawLayout& layout, const Progress& progress) {
  return read_all(*raw_steps(path, layout), progress);
}

}  // namespace pvtc::io
