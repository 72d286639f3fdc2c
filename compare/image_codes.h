// compare/ internal: an image's code values as the integers or unit floats a file stores, shared by the PNG
// writer (png_io.cpp) and the OpenImageIO module (image_oiio.cpp) so both round and clamp alike.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "compare/image.h"

namespace pvtc::compare {

// Code values of `image` converted to integers of full scale `full`, rounded to nearest, clamped; NaN is 0.
template <typename T>
std::vector<T> to_integers(const ConstImageView& image, double full) {
  std::vector<T> out;
  out.reserve(size_t(image.width) * size_t(image.height) * size_t(image.channels));
  const double scale = full / full_scale(image.type);
  const auto fullf = float(full);
  for (int y = 0; y < image.height; ++y) {
    const float* row = image.pixel(0, y);
    for (int i = 0; i < image.width * image.channels; ++i) {
      // The common case, a code value stored at its own scale (a rendered RGBA8 frame to 8-bit PNG): the
      // value itself, as the general formula below gives it, without its double product and lround.
      if (scale == 1.0 && row[i] >= 0.0f && row[i] <= fullf && row[i] == std::trunc(row[i])) {
        out.push_back(T(row[i]));
        continue;
      }
      double v = double(row[i]) * scale;
      v = std::isnan(v) ? 0.0 : std::clamp(v, 0.0, full);
      out.push_back(T(std::lround(v)));
    }
  }
  return out;
}

// Code values of `image` as fractions of full scale.
inline std::vector<float> to_unit_floats(const ConstImageView& image) {
  std::vector<float> out;
  out.reserve(size_t(image.width) * size_t(image.height) * size_t(image.channels));
  const double scale = 1.0 / full_scale(image.type);
  for (int y = 0; y < image.height; ++y) {
    const float* row = image.pixel(0, y);
    for (int i = 0; i < image.width * image.channels; ++i) out.push_back(float(double(row[i]) * scale));
  }
  return out;
}

}  // namespace pvtc::compare
