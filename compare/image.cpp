#include "compare/image.h"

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

}  // namespace pvtc::compare
