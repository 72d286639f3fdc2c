// Synthetic image pairs for compare/'s tests: uniform noise, gradients, single-pixel changes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "compare/image.h"

namespace pvtc::compare::test {

// Integer code values, uniform in [0, full scale].
inline Image noise(int w, int h, int channels, SampleType type, uint32_t seed) {
  Image img(w, h, channels, type);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(0, type == SampleType::u16 ? 65535 : 255);
  for (float& v : img.samples()) v = float(dist(rng));
  return img;
}

// `img` plus integer noise of amplitude ±amp, clamped to [0, 255] (8-bit).
inline Image add_noise(const Image& img, int amp, uint32_t seed) {
  Image out = img;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(-amp, amp);
  for (float& v : out.samples()) v = float(std::clamp(int(v) + dist(rng), 0, 255));
  return out;
}

// A diagonal 8-bit gradient, shifted by `shift` pixels along x; each channel has its own slope.
inline Image gradient(int w, int h, int channels, double shift) {
  Image img(w, h, channels, SampleType::u8);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        double v = (x + shift) * (2.0 + c) + y * (1.0 + 0.5 * c);
        img.at(x, y, c) = float(std::clamp(std::lround(v), 0L, 255L));
      }
  return img;
}

inline Image constant(int w, int h, int channels, SampleType type, float value) {
  Image img(w, h, channels, type);
  for (float& v : img.samples()) v = value;
  return img;
}

}  // namespace pvtc::compare::test
