#include "reference/float32_filter.h"

#include "reference/softpipe_tile_cache.h"

namespace pvtc::reference {
namespace {

ColorF texel_f(const TextureView& t, int32_t i, int32_t j, uint32_t k) {
  return to_float(t.texel(uint32_t(i), uint32_t(j), k));
}

}  // namespace

ColorF sample_linear_1d_f32(const TextureView& t, float s) {
  const FloatTaps x = float_taps_clamp(s, int32_t(t.width));
  return lerp_f32(x.w, texel_f(t, x.i0, 0, 0), texel_f(t, x.i1, 0, 0));
}

ColorF sample_bilinear_f32(const TextureView& t, float s, float tc, uint32_t layer) {
  const FloatTaps x = float_taps_clamp(s, int32_t(t.width));
  const FloatTaps y = float_taps_clamp(tc, int32_t(t.height));
  const ColorF r0 = lerp_f32(x.w, texel_f(t, x.i0, y.i0, layer), texel_f(t, x.i1, y.i0, layer));
  const ColorF r1 = lerp_f32(x.w, texel_f(t, x.i0, y.i1, layer), texel_f(t, x.i1, y.i1, layer));
  return lerp_f32(y.w, r0, r1);
}

ColorF sample_trilinear_f32(const TextureView& t, float s, float tc, float r, DefectSet defects) {
  const FloatTaps x = float_taps_clamp(s, int32_t(t.width));
  const FloatTaps y = float_taps_clamp(tc, int32_t(t.height));
  const FloatTaps z = float_taps_clamp(r, int32_t(t.depth));
  auto reads = softpipe_3d_taps(x.i0, x.i1, y.i0, y.i1, z.i0, z.i1);  // x, then y, then z, as the lerps below
  if (defects.has(DefectId::SoftpipeStaleTile3d)) reads = softpipe_3d_reads(reads);
  ColorF k[8];
  for (size_t i = 0; i < 8; ++i) k[i] = texel_f(t, reads[i].x, reads[i].y, uint32_t(reads[i].z));
  const ColorF b0 = lerp_f32(y.w, lerp_f32(x.w, k[0], k[1]), lerp_f32(x.w, k[2], k[3]));
  const ColorF b1 = lerp_f32(y.w, lerp_f32(x.w, k[4], k[5]), lerp_f32(x.w, k[6], k[7]));
  return lerp_f32(z.w, b0, b1);
}

}  // namespace pvtc::reference
