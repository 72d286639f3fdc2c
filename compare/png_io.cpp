#include "compare/png_io.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "compare/image_codes.h"
#include "util/error.h"

namespace pvtc::compare {

namespace fs = std::filesystem;

namespace {

// libpng reports errors by longjmp to the setjmp of the function that called it. Every libpng call sits in
// decode() or encode(), whose locals are all trivially destructible, so the jump skips no destructor; what
// needs freeing lives in the caller (these structs and the buffers), which the jump never leaves.
struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  bool writing = false;
  ~PngState() {
    if (writing)
      png_destroy_write_struct(&png, info ? &info : nullptr);
    else
      png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

void on_error(png_structp png, png_const_charp message) {
  static_cast<PngState*>(png_get_error_ptr(png))->error = message ? message : "libpng error";
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // e.g. an unknown chunk: the pixels are still read

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

struct Shape {
  uint32_t width = 0, height = 0;
  int channels = 0, bit_depth = 0;
};

// Reads the header, sets the transforms, then (when `rows` is given) the pixels into `rows`.
bool decode(PngState& s, std::FILE* f, Shape& shape, std::vector<uint8_t>& bytes, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_init_io(s.png, f);
  png_read_info(s.png, s.info);
  const int color_type = png_get_color_type(s.png, s.info);
  const int depth = png_get_bit_depth(s.png, s.info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
  if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
  if (png_get_valid(s.png, s.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(s.png);
  if (depth == 16) png_set_swap(s.png);  // network byte order to the host's (x86, ARM: little-endian)
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  shape.width = png_get_image_width(s.png, s.info);
  shape.height = png_get_image_height(s.png, s.info);
  shape.channels = png_get_channels(s.png, s.info);
  shape.bit_depth = png_get_bit_depth(s.png, s.info);
  const size_t row_bytes = png_get_rowbytes(s.png, s.info);
  bytes.resize(row_bytes * shape.height);  // bad_alloc passes as an exception: no libpng frame is below
  rows.resize(shape.height);
  for (uint32_t y = 0; y < shape.height; ++y) rows[y] = bytes.data() + y * row_bytes;
  png_read_image(s.png, rows.data());
  png_read_end(s.png, nullptr);
  return true;
}

struct Sink {
  std::vector<uint8_t>* out = nullptr;
  bool out_of_memory = false;
};

void append(png_structp png, png_bytep data, size_t size) {
  Sink* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->insert(sink->out->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    sink->out_of_memory = true;
  }
  if (sink->out_of_memory) png_error(png, "out of memory");
}
void flush(png_structp) {}

bool encode(PngState& s, Sink& sink, const Shape& shape, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  static constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                        PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_write_fn(s.png, &sink, &append, &flush);
  // zlib's run-length strategy and the Up filter on every row: rendered frames are runs of transparent
  // black around smooth colour, where RLE matches what level 3's search finds, in about half its time and
  // no larger (level 6: seven times slower, 14 % smaller; docs/bench-oneshot.md, "2026-12-17"). A render's
  // image is written once, and the user waits for it.
  png_set_compression_level(s.png, 1);
  png_set_compression_strategy(s.png, Z_RLE);
  png_set_filter(s.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(s.png, s.info, shape.width, shape.height, shape.bit_depth, kColorTypes[shape.channels - 1],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(s.png, s.info);
  if (shape.bit_depth == 16) png_set_swap(s.png);
  png_write_image(s.png, rows.data());
  png_write_end(s.png, nullptr);
  return true;
}

// The PNG file's bytes for rows of shape.width × channels samples (libpng only reads them).
std::vector<uint8_t> encode_rows(const fs::path& path, const Shape& shape, std::vector<png_bytep>& rows) {
  const size_t row_bytes = size_t(shape.width) * size_t(shape.channels) * size_t(shape.bit_depth / 8);
  PngState s;
  s.writing = true;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, &on_error, &on_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw FileError(path, "cannot write PNG: libpng could not start");
  std::vector<uint8_t> encoded;
  encoded.reserve(row_bytes * shape.height / 4 + 1024);
  Sink sink{&encoded};
  if (!encode(s, sink, shape, rows)) throw FileError(path, "cannot write PNG: " + s.error);
  return encoded;
}

}  // namespace

bool is_png_file(const fs::path& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  png_byte sig[8] = {};
  return f && std::fread(sig, 1, sizeof sig, f.get()) == sizeof sig && png_sig_cmp(sig, 0, sizeof sig) == 0;
}

bool has_png_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png";
}

Image read_png(const fs::path& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, "cannot open for reading");
  PngState s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, &on_error, &on_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.png || !s.info) throw FileError(path, "cannot read as PNG: libpng could not start");
  Shape shape;
  std::vector<uint8_t> bytes;
  std::vector<png_bytep> rows;
  if (!decode(s, f.get(), shape, bytes, rows)) throw FileError(path, "cannot read as PNG: " + s.error);
  if (shape.width == 0 || shape.height == 0) throw FileError(path, "has no pixels");

  const SampleType type = shape.bit_depth == 16 ? SampleType::u16 : SampleType::u8;
  Image img;
  try {
    img = Image(int(shape.width), int(shape.height), shape.channels, type);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("unusable size: ") + e.what());
  }
  float* out = img.samples().data();
  const size_t n = size_t(shape.width) * shape.height * size_t(shape.channels);
  if (type == SampleType::u16) {
    for (size_t i = 0; i < n; ++i) {
      uint16_t v;
      std::memcpy(&v, bytes.data() + 2 * i, 2);
      out[i] = float(v);
    }
  } else {
    for (size_t i = 0; i < n; ++i) out[i] = float(bytes[i]);
  }
  return img;
}

std::vector<uint8_t> encode_png(const fs::path& path, const ConstImageView& image, SampleType file_type) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4)
    throw FileError(path, "cannot write an image of " + std::to_string(image.width) + "x" +
                              std::to_string(image.height) + " pixels and " + std::to_string(image.channels) +
                              " channels as PNG");
  Shape shape{uint32_t(image.width), uint32_t(image.height), image.channels, file_type == SampleType::u16 ? 16 : 8};
  std::vector<uint8_t> b8;
  std::vector<uint16_t> b16;
  uint8_t* base = nullptr;
  if (file_type == SampleType::f16 || file_type == SampleType::f32) {
    // Float samples as OpenImageIO converted them to 8 bits, in float: u·255 + ½, truncated, clamped (its
    // exact halves differ from to_integers' double arithmetic: 0.7f·255 is 178.5 in float).
    const std::vector<float> unit = to_unit_floats(image);
    b8.resize(unit.size());
    for (size_t i = 0; i < unit.size(); ++i)
      b8[i] = std::isnan(unit[i]) ? 0 : uint8_t(std::clamp(unit[i] * 255.0f + 0.5f, 0.0f, 255.0f));
    base = b8.data();
  } else if (shape.bit_depth == 8)
    b8 = to_integers<uint8_t>(image, 255.0), base = b8.data();
  else
    b16 = to_integers<uint16_t>(image, 65535.0), base = reinterpret_cast<uint8_t*>(b16.data());
  const size_t row_bytes = size_t(image.width) * size_t(image.channels) * size_t(shape.bit_depth / 8);
  std::vector<png_bytep> rows(shape.height);
  for (uint32_t y = 0; y < shape.height; ++y) rows[y] = base + y * row_bytes;
  return encode_rows(path, shape, rows);
}

std::vector<uint8_t> encode_png_rgba8(const fs::path& path, std::span<const uint8_t> rgba, int width, int height) {
  if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * size_t(height) * 4)
    throw std::invalid_argument("RGBA8 pixels: " + std::to_string(rgba.size()) + " bytes for a " +
                                std::to_string(width) + "x" + std::to_string(height) + " image");
  const Shape shape{uint32_t(width), uint32_t(height), 4, 8};
  std::vector<png_bytep> rows(shape.height);  // the file's top row is GL's last
  for (uint32_t y = 0; y < shape.height; ++y)
    rows[y] = const_cast<png_bytep>(rgba.data() + size_t(shape.height - 1 - y) * size_t(width) * 4);
  return encode_rows(path, shape, rows);
}

}  // namespace pvtc::compare
