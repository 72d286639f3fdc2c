#include "compare/image.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "util/checked.h"

namespace pvtc::compare {

std::string_view sample_type_name(SampleType t) {
  switch (t) {
    case SampleType::u8:
      return "uint8";
    case SampleType::u16:
      return "uint16";
    case SampleType::f16:
      return "half";
    case SampleType::f32:
      return "float";
  }
  return "?";
}

double full_scale(SampleType t) {
  switch (t) {
    case SampleType::u8:
      return 255.0;
    case SampleType::u16:
      return 65535.0;
    case SampleType::f16:
    case SampleType::f32:
      return 1.0;
  }
  return 1.0;
}

double to_lsb(SampleType t) { return 255.0 / full_scale(t); }

std::string_view channel_name(int channels, int c) {
  static constexpr std::string_view kNames[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  if (channels < 1 || channels > 4 || c < 0 || c >= channels) return "?";
  return kNames[channels - 1][c];
}

Image::Image(int width, int height, int channels, SampleType type)
    : width_(width), height_(height), channels_(channels), type_(type) {
  if (channels < 1 || channels > 4)
    throw std::invalid_argument("an image has 1 to 4 channels, not " + std::to_string(channels));
  if (width < 0 || height < 0) throw std::invalid_argument("negative image size");
  auto n = checked_product(uint64_t(width), uint64_t(height), uint64_t(channels));
  if (!n || *n > (uint64_t(1) << 40)) throw std::invalid_argument("image too large");
  samples_.assign(size_t(*n), 0.0f);
}

void flip_rows(std::span<uint8_t> pixels, size_t row_bytes) {
  if (row_bytes == 0) return;
  const size_t rows = pixels.size() / row_bytes;
  for (size_t y = 0; y < rows / 2; ++y)
    std::swap_ranges(pixels.begin() + ptrdiff_t(y * row_bytes), pixels.begin() + ptrdiff_t((y + 1) * row_bytes),
                     pixels.begin() + ptrdiff_t((rows - 1 - y) * row_bytes));
}

Image image_from_gl_rgba8(std::span<const uint8_t> rgba, int width, int height) {
  Image image(width, height, 4, SampleType::u8);
  if (rgba.size() != size_t(width) * size_t(height) * 4)
    throw std::invalid_argument("RGBA8 pixels: " + std::to_string(rgba.size()) + " bytes for a " +
                                std::to_string(width) + "x" + std::to_string(height) + " image");
  const size_t row = size_t(width) * 4;
  std::span<float> out = image.samples();
  for (int y = 0; y < height; ++y) {
    const uint8_t* src = rgba.data() + size_t(height - 1 - y) * row;  // GL row 0 is the bottom one
    std::copy(src, src + row, out.begin() + ptrdiff_t(size_t(y) * row));
  }
  return image;
}

}  // namespace pvtc::compare
