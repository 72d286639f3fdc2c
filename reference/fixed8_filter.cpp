#include "reference/fixed8_filter.h"

#include <algorithm>
#include <cmath>

namespace pvtc::reference {
namespace {

int32_t wrap_index(int64_t i, uint32_t size, Wrap wrap) {
  if (wrap == Wrap::ClampToEdge) return int32_t(std::clamp<int64_t>(i, 0, int64_t(size) - 1));
  int64_t m = i % int64_t(size);
  return int32_t(m < 0 ? m + size : m);
}

bool is_pot(uint32_t size) { return (size & (size - 1)) == 0; }

// fp32 fract as the SIMD code computes it: s − floor(s), which may round up to 1 for tiny negative s.
float fract(float s) { return std::isnan(s) ? 0.0f : s - std::floor(s); }

AxisTaps npot_repeat_taps(float s, uint32_t size, const FilterPrecision& p) {
  float x = fract(s) * float(size);    // fp32
  x = x * float(1u << p.weight_bits);  // exact (power of two)
  const int64_t r =
      p.coord_rounding == CoordRounding::NearestEven ? int64_t(std::nearbyint(x)) : int64_t(std::floor(x));
  const int64_t u = r - (int64_t(1) << (p.weight_bits - 1));
  int64_t i0 = u >> p.weight_bits;
  if (i0 < 0) i0 = int64_t(size) - 1;
  i0 = std::min<int64_t>(i0, int64_t(size) - 1);
  AxisTaps taps;
  taps.w = uint32_t(u & ((int64_t(1) << p.weight_bits) - 1));
  taps.i0 = int32_t(i0);
  taps.i1 = i0 == int64_t(size) - 1 ? 0 : int32_t(i0 + 1);
  return taps;
}

}  // namespace

AxisTaps linear_taps(float s, uint32_t size, Wrap wrap, const FilterPrecision& p) {
  if (wrap == Wrap::Repeat && p.npot_repeat_fract && !is_pot(size)) return npot_repeat_taps(s, size, p);
  const float scale = float(size) * float(1u << p.weight_bits);  // exact for any realistic size
  float x = s * scale;                                           // one fp32 multiply, never fused
  constexpr float kLimit = 1073741824.0f;                        // 2^30
  if (!(x > -kLimit)) x = -kLimit;                               // also maps NaN to the lower limit
  if (x > kLimit) x = kLimit;
  const int64_t r =
      p.coord_rounding == CoordRounding::NearestEven ? int64_t(std::nearbyint(x)) : int64_t(std::floor(x));
  const int64_t u = r - (int64_t(1) << (p.weight_bits - 1));
  const int64_t i0 = u >> p.weight_bits;  // flooring shift
  AxisTaps taps;
  taps.w = uint32_t(u & ((int64_t(1) << p.weight_bits) - 1));
  taps.i0 = wrap_index(i0, size, wrap);
  taps.i1 = wrap_index(i0 + 1, size, wrap);
  return taps;
}

int32_t nearest_tap(float s, uint32_t size, Wrap wrap, const FilterPrecision& p) {
  if (wrap == Wrap::Repeat && p.npot_repeat_fract && !is_pot(size)) {
    const float f = std::min(fract(s), 0x1.fffffep-1f);
    return std::min(int32_t(f * float(size)), int32_t(size) - 1);  // truncation; f · size < size
  }
  float x = s * float(size);
  constexpr float kLimit = 1073741824.0f;
  if (!(x > -kLimit)) x = -kLimit;
  if (x > kLimit) x = kLimit;
  return wrap_index(int64_t(std::floor(x)), size, wrap);
}

Texel lerp_fixed(uint32_t w, const Texel& a, const Texel& b, const FilterPrecision& p) {
  Texel r;
  for (int c = 0; c < 4; ++c) r[c] = lerp_fixed(w, a[c], b[c], p);
  return r;
}

Texel sample_linear_1d(const TextureView& t, float s, Wrap wrap, const FilterPrecision& p) {
  const AxisTaps x = linear_taps(s, t.width, wrap, p);
  return lerp_fixed(x.w, t.texel(x.i0, 0, 0), t.texel(x.i1, 0, 0), p);
}

Texel sample_bilinear(const TextureView& t, float s, float tc, uint32_t layer, Wrap wrap, const FilterPrecision& p) {
  const AxisTaps x = linear_taps(s, t.width, wrap, p);
  const AxisTaps y = linear_taps(tc, t.height, wrap, p);
  const Texel row0 = lerp_fixed(x.w, t.texel(x.i0, y.i0, layer), t.texel(x.i1, y.i0, layer), p);
  const Texel row1 = lerp_fixed(x.w, t.texel(x.i0, y.i1, layer), t.texel(x.i1, y.i1, layer), p);
  return lerp_fixed(y.w, row0, row1, p);
}

Texel sample_trilinear(const TextureView& t, float s, float tc, float r, Wrap wrap, const FilterPrecision& p) {
  const AxisTaps z = linear_taps(r, t.depth, wrap, p);
  return lerp_fixed(z.w, sample_bilinear(t, s, tc, uint32_t(z.i0), wrap, p),
                    sample_bilinear(t, s, tc, uint32_t(z.i1), wrap, p), p);
}

Texel sample_nearest(const TextureView& t, float s, float tc, float r, Wrap wrap, const FilterPrecision& p) {
  const int32_t i = nearest_tap(s, t.width, wrap, p);
  const int32_t j = nearest_tap(tc, t.height, wrap, p);
  const int32_t k = t.depth > 1 ? nearest_tap(r, t.depth, wrap, p) : 0;
  return t.texel(uint32_t(i), uint32_t(j), uint32_t(k));
}

}  // namespace pvtc::reference
