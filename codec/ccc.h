// The E-PVTC Compression Correction Code (SPEC §4), one definition for every part that applies it.
//
// Texel alpha k (0..15) decodes to α = 17k/255 = k/15. The corrected value of a fetched channel v is
//   exact  (default):  v' = v + α·(15/255) − 7/255   → correction (k − 7)/255: exactly −7..+8 LSB
//   thesis (eq. 4.6):  v' = v + α/16 − 7/255         → correction k/240 − 7/255: steps of 255/240 LSB
//
// 8-bit form (the CPU decoder, `pvtc decode`, the encoders' error metric): v' = clamp(v + offset(k), 0, 255).
//   exact:  offset = k − 7.
//   thesis: 255·(v/255 + k/240 − 7/255) = v − 7 + 17k/16, rounded to nearest with ties upwards
//           (floor(x + 1/2)); the only tie is k = 8 (17·8/16 = 8.5 → 9). Since v is an integer the
//           rounding is independent of v, so offset = floor(17k/16 + 1/2) − 7:
//           −7..0 for k = 0..7, then +2..+9 for k = 8..15 (+1 is not reachable).
// Float form (the shader and the reference renderer, fp32, unfused, in this order of operations):
//   exact:  (v + a·(15/255)) − 7/255      thesis: (v + a·(1/16)) − 7/255
//   with the constants rounded to fp32 once. Its result is not clamped here (the transfer-function
//   lookup clamps) and not rounded to 8 bits, so it may differ from the 8-bit form by rounding.
#pragma once

#include <algorithm>
#include <cstdint>

#include "codec/profile.h"

namespace pvtc {

// The bias of both formulas in 8-bit units: 7/255.
inline constexpr int kCccBias8 = 7;

// The scale per unit of alpha in exact arithmetic: 15/255 (exact) or 1/16 (thesis). Applied to an 8-bit
// alpha value a8 = 17k it gives the correction in 8-bit units (a8 · scale = k for the exact formula).
constexpr double ccc_scale(CccFormula f) { return f == CccFormula::Exact ? 15.0 / 255.0 : 1.0 / 16.0; }

// The float form's constants, rounded to fp32 once: what the shader's uniforms hold.
struct CccFloatConstants {
  float scale;  // fp32(ccc_scale(f))
  float bias;   // fp32(7/255)
};
constexpr CccFloatConstants ccc_float_constants(CccFormula f) {
  return {float(ccc_scale(f)), float(double(kCccBias8) / 255.0)};
}

// Corrected-minus-fetched value of code k in 8-bit units (the 8-bit form above).
constexpr int ccc_offset(CccFormula f, int k) {
  return f == CccFormula::Exact ? k - kCccBias8 : (17 * k + 8) / 16 - kCccBias8;
}

// The corrected 8-bit value of a decoded 8-bit channel v under code k.
constexpr uint8_t ccc_correct8(CccFormula f, int v, int k) { return uint8_t(std::clamp(v + ccc_offset(f, k), 0, 255)); }

// The float form: v and a are the fetched channel and alpha in [0, 1].
inline float ccc_correct_float(CccFormula f, float v, float a) {
  const CccFloatConstants k = ccc_float_constants(f);
  const float corrected = v + a * k.scale;
  return corrected - k.bias;
}

// The fixed-point form of the shader's 8-bit layer path (gpu/slice_renderer.cpp, reference/sample_fetch.h):
// c and a8 are the 8-bit filtered channel and alpha; ((c + a8 · scale) − 7) · fp32(1/255) in fp32, unfused,
// in this order of operations.
inline float ccc_correct_fixed8(CccFormula f, int c, int a8) {
  const float corr = float(a8) * ccc_float_constants(f).scale;
  const float sum = float(c) + corr;
  const float shifted = sum - float(kCccBias8);
  return shifted * (1.0f / 255.0f);
}

}  // namespace pvtc
