// Inline forms of the fixed-point model's hottest steps for the reference renderer: linear_taps under
// CLAMP_TO_EDGE and the llvmpipe precision, lerp_fixed, and the transfer lookup. They are the same arithmetic
// as fixed8_filter.cpp for every coordinate the renderer passes (|s · size · 256| < 2^30, not NaN);
// renderer_test.cpp checks them against it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "reference/texel.h"
#include "reference/transfer_table.h"

namespace pvtc::reference {

// Round to nearest, ties to even, as std::nearbyint in the default rounding mode (cvtss2si uses MXCSR's,
// which is round-to-nearest-even unless a caller changed it, the same assumption nearbyint makes).
inline int32_t round_even(float x) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(x));
#else
  return int32_t(std::nearbyint(x));
#endif
}

struct Taps {
  int32_t i0, i1;
  uint32_t w;
};

// linear_taps(s, size, Wrap::ClampToEdge) with scale = fp32(size · 256).
inline Taps clamp_taps(float s, float scale, int32_t size) {
  const float x = s * scale;
  const int32_t u = round_even(x) - 128;
  const int32_t i0 = u >> 8;
  return {std::clamp(i0, 0, size - 1), std::clamp(i0 + 1, 0, size - 1), uint32_t(u & 255)};
}

inline uint8_t lerp8(uint32_t w, uint8_t a, uint8_t b) {
  return uint8_t(int32_t(a) + ((int32_t(w) * (int32_t(b) - int32_t(a)) + 128) >> 8));
}

// transfer_lookup(table, s).
inline Texel transfer_lookup_fast(const Texel* table, float s) {
  const Taps t = clamp_taps(s, float(kTransferTableSize) * 256.0f, int32_t(kTransferTableSize));
  const Texel& a = table[t.i0];
  const Texel& b = table[t.i1];
  return {lerp8(t.w, a[0], b[0]), lerp8(t.w, a[1], b[1]), lerp8(t.w, a[2], b[2]), lerp8(t.w, a[3], b[3])};
}

}  // namespace pvtc::reference
