#include "reference/exact_filter.h"

#include <algorithm>
#include <cmath>

namespace pvtc::reference {
namespace {

struct FloatTaps {
  uint32_t i0, i1;
  double w;
};

uint32_t wrap_index(double i, uint32_t size, Wrap wrap) {
  if (wrap == Wrap::ClampToEdge) return uint32_t(std::clamp(i, 0.0, double(size) - 1.0));
  double m = std::fmod(i, double(size));
  if (m < 0) m += size;
  return uint32_t(m);
}

FloatTaps taps(double s, uint32_t size, Wrap wrap) {
  const double u = std::clamp(s * size - 0.5, -1e9, 1e9);
  const double i0 = std::floor(u);
  return {wrap_index(i0, size, wrap), wrap_index(i0 + 1, size, wrap), u - i0};
}

FloatTexel to_float(const Texel& t) { return {double(t[0]), double(t[1]), double(t[2]), double(t[3])}; }

FloatTexel lerp(double w, const FloatTexel& a, const FloatTexel& b) {
  FloatTexel r;
  for (int c = 0; c < 4; ++c) r[c] = a[c] + w * (b[c] - a[c]);
  return r;
}

}  // namespace

FloatTexel sample_linear_1d_float(const TextureView& t, double s, Wrap wrap) {
  const FloatTaps x = taps(s, t.width, wrap);
  return lerp(x.w, to_float(t.texel(x.i0, 0, 0)), to_float(t.texel(x.i1, 0, 0)));
}

FloatTexel sample_bilinear_float(const TextureView& t, double s, double tc, uint32_t layer, Wrap wrap) {
  const FloatTaps x = taps(s, t.width, wrap);
  const FloatTaps y = taps(tc, t.height, wrap);
  const FloatTexel row0 = lerp(x.w, to_float(t.texel(x.i0, y.i0, layer)), to_float(t.texel(x.i1, y.i0, layer)));
  const FloatTexel row1 = lerp(x.w, to_float(t.texel(x.i0, y.i1, layer)), to_float(t.texel(x.i1, y.i1, layer)));
  return lerp(y.w, row0, row1);
}

FloatTexel sample_trilinear_float(const TextureView& t, double s, double tc, double r, Wrap wrap) {
  const FloatTaps z = taps(r, t.depth, wrap);
  return lerp(z.w, sample_bilinear_float(t, s, tc, z.i0, wrap), sample_bilinear_float(t, s, tc, z.i1, wrap));
}

}  // namespace pvtc::reference
