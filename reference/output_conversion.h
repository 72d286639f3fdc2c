// Conversions between 8-bit unorm values and the floats a shader sees (SPEC §7): a filtered 8-bit result k
// reaches the shader as k · fp32(1/255); a fragment output x is stored as clamp(RNE(fp32(x · 255)), 0, 255)
// (OutputModel::NearestEven; softpipe computes it in two fp32 steps that give the same bytes, below).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace pvtc::reference {

inline float unorm8_to_float(uint8_t k) { return float(k) * (1.0f / 255.0f); }

inline uint8_t unorm8_from_float(float x) {
  const float y = x * 255.0f;  // one fp32 multiply
  if (!(y > 0.0f)) return 0;   // negative, zero and NaN
  if (y >= 255.0f) return 255;
  return uint8_t(std::nearbyint(y));  // default rounding mode: to nearest even
}

// softpipe's form (Mesa's float_to_ubyte): x ≤ 0 (or NaN): 0; x ≥ 1: 255; else the low mantissa byte of
// y = fp32(fp32(x · 255/256) + 2^15), whose unit in the last place is 2^-8, i.e. RNE(fp32(x · 255/256) · 256).
// fp32(x · 255/256) · 256 = fp32(x · 255) exactly (a power-of-two scale commutes with rounding), so this is
// unorm8_from_float; output_conversion_test.cpp holds the two equal. Kept to state softpipe's arithmetic.
inline uint8_t unorm8_from_float_two_step(float x) {
  if (!(x > 0.0f)) return 0;
  if (x >= 1.0f) return 255;
  const float scaled = x * (255.0f / 256.0f);
  const float biased = scaled + 32768.0f;
  uint32_t bits = 0;
  std::memcpy(&bits, &biased, sizeof bits);
  return uint8_t(bits & 0xFF);
}

}  // namespace pvtc::reference
