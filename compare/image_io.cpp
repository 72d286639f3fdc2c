#include "compare/image_io.h"

#include <system_error>

#include "compare/image_module.h"
#include "compare/png_io.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/module.h"

namespace pvtc::compare {

namespace fs = std::filesystem;

const ImageModule& image_module() {
  return module_api<ImageModule>(kImageModuleName, "reading or writing image files other than PNG");
}

Image read_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path, "no such file");
  if (fs::is_directory(path, ec)) throw FileError(path, "is a directory, not an image");
  // By content, as OpenImageIO would: a PNG file read under any name is read as PNG.
  if (is_png_file(path)) return read_png(path);
  return image_module().read(path);
}

namespace {

// Encoded in memory, then written by AtomicFile, which checks every write (a full disk fails the command
// and keeps the earlier file: tests/fault/disk_full.sh).
void write_file(const fs::path& path, const std::vector<uint8_t>& encoded) {
  AtomicFile file(path);
  file.write(encoded.data(), encoded.size());
  file.commit();
}

}  // namespace

void write_image(const fs::path& path, const ConstImageView& image, SampleType file_type) {
  if (!has_png_extension(path)) return image_module().write(path, image, file_type);
  write_file(path, encode_png(path, image, file_type));
}

void check_image_output(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FileError(path, "cannot be written: " + dir.string() + " is not a directory");
  if (!has_png_extension(path)) image_module();
}

void write_gl_rgba8(const fs::path& path, std::span<const uint8_t> rgba, int width, int height) {
  if (!has_png_extension(path)) return write_image(path, image_from_gl_rgba8(rgba, width, height));
  write_file(path, encode_png_rgba8(path, rgba, width, height));
}

}  // namespace pvtc::compare
