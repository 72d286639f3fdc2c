// Filtered texture fetches under the 8-bit fixed-point model of llvmpipe (SPEC §7), parameterised by a
// FilterPrecision: per axis u = round(fp32(s · fp32(size · 2^bits))) − 2^(bits−1), i0 = u >> bits,
// w = u & (2^bits − 1), i1 = i0 + 1, taps wrapped (CLAMP_TO_EDGE clamps both to [0, size−1], REPEAT on a
// power-of-two size takes them modulo size; REPEAT on any other size first wraps the float coordinate, see
// linear_taps);
// per channel lerp(w, a, b) = a + ((w·(b − a) + 2^(bits−1)) >> bits), rounded to 8 bits after each lerp,
// x first, then y, then z. The result k stands for the float k · fp32(1/255) (output_conversion.h).
#pragma once

#include <cstdint>

#include "reference/filter_precision.h"
#include "reference/texel.h"

namespace pvtc::reference {

// Taps and weight along one axis. w is the weight of i1 in units of 2^-weight_bits.
struct AxisTaps {
  int32_t i0 = 0, i1 = 0;
  uint32_t w = 0;
};

// s is the normalised coordinate (texel centres at (i + 0.5) / size); size >= 1. With p.npot_repeat_fract
// (llvmpipe), REPEAT on a size that is not a power of two computes u = round(fp32(fp32(fract(s) · size) ·
// 2^bits)) − 2^(bits−1), i0 = u >> bits, i0 = size − 1 if negative, min(i0, size − 1), i1 = i0 + 1 or 0
// after the last texel. Coordinates so large that
// s · size · 2^bits leaves ±2^30 are clamped there first (drivers differ beyond that; none of the
// renderers produce them).
AxisTaps linear_taps(float s, uint32_t size, Wrap wrap, const FilterPrecision& p = kLlvmpipeFilter);

// GL_NEAREST: floor(fp32(s · size)), wrapped. With p.npot_repeat_fract, REPEAT on a size that is not a
// power of two is trunc(fp32(min(fract(s), 1 − 2^−24) · size)) instead.
int32_t nearest_tap(float s, uint32_t size, Wrap wrap, const FilterPrecision& p = kLlvmpipeFilter);

// One lerp of 8-bit values with a weight of p.weight_bits bits.
inline uint8_t lerp_fixed(uint32_t w, uint8_t a, uint8_t b, const FilterPrecision& p = kLlvmpipeFilter) {
  const int32_t d = int32_t(b) - int32_t(a);
  const int32_t half = p.lerp_rounding == LerpRounding::HalfUp ? (1 << (p.weight_bits - 1)) : 0;
  // Arithmetic (flooring) shift of a possibly negative product, as the SIMD code does.
  return uint8_t(int32_t(a) + ((int32_t(w) * d + half) >> p.weight_bits));
}
Texel lerp_fixed(uint32_t w, const Texel& a, const Texel& b, const FilterPrecision& p = kLlvmpipeFilter);

// GL_LINEAR on a 1D texture (t.width texels; height and depth ignored): the transfer-function lookup.
Texel sample_linear_1d(const TextureView& t, float s, Wrap wrap, const FilterPrecision& p = kLlvmpipeFilter);
// GL_LINEAR within one layer (z index) of a 2D or 2D-array texture.
Texel sample_bilinear(const TextureView& t, float s, float tc, uint32_t layer, Wrap wrap,
                      const FilterPrecision& p = kLlvmpipeFilter);
// GL_LINEAR on a 3D texture: two bilinear fetches in slices i0, i1 along z, then a z lerp with the
// same fixed-point weight. This is also the model of the 2D-array path's in-shader layer interpolation
// (SPEC §6), which must equal a hardware 3D fetch.
Texel sample_trilinear(const TextureView& t, float s, float tc, float r, Wrap wrap,
                       const FilterPrecision& p = kLlvmpipeFilter);
// GL_NEAREST: floor(fp32(s · size)) per axis; r is ignored when t.depth == 1.
Texel sample_nearest(const TextureView& t, float s, float tc, float r, Wrap wrap,
                     const FilterPrecision& p = kLlvmpipeFilter);

}  // namespace pvtc::reference
