// Conversions between 8-bit unorm values and the floats a shader sees (SPEC §7): a filtered 8-bit result k
// reaches the shader as k · fp32(1/255); a fragment output x is stored as clamp(RNE(fp32(x · 255)), 0, 255).
#pragma once

#include <cmath>
#include <cstdint>

namespace pvtc::reference {

inline float unorm8_to_float(uint8_t k) { return float(k) * (1.0f / 255.0f); }

inline uint8_t unorm8_from_float(float x) {
  const float y = x * 255.0f;  // one fp32 multiply
  if (!(y > 0.0f)) return 0;   // negative, zero and NaN
  if (y >= 255.0f) return 255;
  return uint8_t(std::nearbyint(y));  // default rounding mode: to nearest even
}

}  // namespace pvtc::reference
