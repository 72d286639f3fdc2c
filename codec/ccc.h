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

// Corrected-minus-fetched value of code k in 8-bit units (the 8-bit form above).
constexpr int ccc_offset(CccFormula f, int k) {
  return f == CccFormula::Exact ? k - 7 : (17 * k + 8) / 16 - 7;
}

// The corrected 8-bit value of a decoded 8-bit channel v under code k.
constexpr uint8_t ccc_correct8(CccFormula f, int v, int k) {
  return uint8_t(std::clamp(v + ccc_offset(f, k), 0, 255));
}

// The float form: v and a are the fetched channel and alpha in [0, 1].
inline float ccc_correct_float(CccFormula f, float v, float a) {
  const float scale = f == CccFormula::Exact ? float(15.0 / 255.0) : 1.0f / 16.0f;
  const float bias = float(7.0 / 255.0);
  const float corrected = v + a * scale;
  return corrected - bias;
}

}  // namespace pvtc
