// The float32 filter model (driver model `softpipe`, SPEC §11): GL_LINEAR under CLAMP_TO_EDGE as softpipe
// computes it, every operation one fp32 rounding, nothing fused. Per axis u = clamp(fp32(s · size), 0, size)
// − 0.5, i0 = floor(u), w = u − floor(u), taps i0 and i0 + 1 clamped to [0, size − 1]; texels as
// k · fp32(1/255); lerp(w, a, b) = a + w·(b − a); x first, then y, then z. (The order of operations was read
// from Mesa's sp_tex_sample.c and is what the probes hold the driver to; docs/driver-models.md.)
// The fixed-point model beside it is fixed8_filter.h; the double-precision one exact_filter.h.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "reference/driver_defect.h"
#include "reference/output_conversion.h"
#include "reference/texel.h"

namespace pvtc::reference {

using ColorF = std::array<float, 4>;

struct FloatTaps {
  int32_t i0 = 0, i1 = 0;
  float w = 0;  // weight of i1
};

inline FloatTaps float_taps_clamp(float s, int32_t size) {
  const float n = float(size);
  float u = s * n;
  u = u > 0.0f ? (u > n ? n : u) : 0.0f;  // NaN → 0, as C's CLAMP macro
  u = u - 0.5f;
  const float f = std::floor(u);
  const int32_t i = int32_t(f);
  return {std::max(i, 0), std::min(i + 1, size - 1), u - f};
}

inline float lerp_f32(float w, float a, float b) {
  const float d = b - a;
  const float m = w * d;
  return a + m;
}

inline ColorF to_float(const Texel& t) {
  return {unorm8_to_float(t[0]), unorm8_to_float(t[1]), unorm8_to_float(t[2]), unorm8_to_float(t[3])};
}

// The float32 row's output conversion of a colour, in softpipe's form (equal to unorm8_from_float).
inline Texel to_unorm8_two_step(const ColorF& c) {
  return {unorm8_from_float_two_step(c[0]), unorm8_from_float_two_step(c[1]), unorm8_from_float_two_step(c[2]),
          unorm8_from_float_two_step(c[3])};
}

inline ColorF lerp_f32(float w, const ColorF& a, const ColorF& b) {
  return {lerp_f32(w, a[0], b[0]), lerp_f32(w, a[1], b[1]), lerp_f32(w, a[2], b[2]), lerp_f32(w, a[3], b[3])};
}

// GL_LINEAR, CLAMP_TO_EDGE, on a 1D texture (t.width texels): the transfer-function lookup.
ColorF sample_linear_1d_f32(const TextureView& t, float s);
// Within layer `layer` of a 2D or 2D-array texture.
ColorF sample_bilinear_f32(const TextureView& t, float s, float tc, uint32_t layer);
// On a 3D texture; where `defects` holds softpipe-3d-stale-tile, the taps read the texels
// softpipe_tile_cache.h says softpipe reads.
ColorF sample_trilinear_f32(const TextureView& t, float s, float tc, float r, DefectSet defects = {});

// The lookup of a 256-entry RGBA8 table (reference::TransferTable's data) at s.
inline ColorF transfer_lookup_f32(const Texel* table, int32_t entries, float s) {
  const FloatTaps x = float_taps_clamp(s, entries);
  return lerp_f32(x.w, to_float(table[x.i0]), to_float(table[x.i1]));
}

}  // namespace pvtc::reference
