#include "reference/trace.h"

#include <stdexcept>
#include <string>

#include "codec/ccc.h"
#include "reference/blend.h"
#include "reference/fast_taps.h"
#include "reference/output_conversion.h"

namespace pvtc::reference {
namespace {

// The filtered value of one sample, operation for operation as renderer.cpp's Sampler::value (without
// empty-space skipping, which never changes a pixel).
struct TraceSampler {
  const Scene& scene;
  const FrameVolume& vol;
  int32_t tx, ty, tz;
  float xs, ys, zs, sx, sy, ccc_scale;

  TraceSampler(const Scene& s, const FrameVolume& v) : scene(s), vol(v) {
    tx = int32_t(v.texture.x);
    ty = int32_t(v.texture.y);
    tz = int32_t(v.texture.z);
    xs = float(v.texture.x) * 256.0f;
    ys = float(v.texture.y) * 256.0f;
    zs = float(v.texture.z) * 256.0f;
    sx = float(double(v.extent.x) / v.texture.x);
    sy = float(double(v.extent.y) / v.texture.y);
    ccc_scale = s.ccc == CccFormula::Exact ? float(15.0 / 255.0) : 1.0f / 16.0f;
  }

  uint8_t at(int32_t i, int32_t j, int32_t k, uint32_t ch) const {
    return vol.texels[((size_t(k) * uint32_t(ty) + uint32_t(j)) * uint32_t(tx) + uint32_t(i)) * vol.channels + ch];
  }
  uint8_t bilinear(const Taps& x, const Taps& y, int32_t k, uint32_t ch) const {
    const uint8_t r0 = lerp8(x.w, at(x.i0, y.i0, k, ch), at(x.i1, y.i0, k, ch));
    const uint8_t r1 = lerp8(x.w, at(x.i0, y.i1, k, ch), at(x.i1, y.i1, k, ch));
    return lerp8(y.w, r0, r1);
  }

  float value(const Vec3f& v, TraceSample& s) const {
    const bool raw = vol.format == Format::Raw;
    const Taps x = clamp_taps(raw ? v[0] : v[0] * sx, xs, tx);
    const Taps y = clamp_taps(raw ? v[1] : v[1] * sy, ys, ty);
    const Taps z = clamp_taps(v[2], zs, tz);
    for (int l = 0; l < 2; ++l)
      for (int q = 0; q < 4; ++q)
        s.taps[size_t(l * 4 + q)] = {q & 1 ? x.i1 : x.i0, q & 2 ? y.i1 : y.i0, l ? z.i1 : z.i0};
    s.weights = {x.w, y.w, z.w};
    s.block = {(x.w >= 128 ? x.i1 : x.i0) / 4, (y.w >= 128 ? y.i1 : y.i0) / 4, z.w >= 128 ? z.i1 : z.i0};
    const uint8_t a = bilinear(x, y, z.i0, 0), b = bilinear(x, y, z.i1, 0);
    const bool fixed = scene.layers == LayerInterpolation::Fixed8;
    if (raw) return unorm8_to_float(lerp8(z.w, a, b));
    if (vol.format == Format::PVTC) {
      if (fixed) return float(lerp8(z.w, a, b)) * (1.0f / 255.0f);
      const float wf = float(z.w) * (1.0f / 256.0f);
      const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
      const float d = fb - fa;
      const float m = wf * d;
      return fa + m;
    }
    const uint8_t ka = bilinear(x, y, z.i0, 1), kb = bilinear(x, y, z.i1, 1);
    if (fixed) {
      const int c = lerp8(z.w, a, b), k = lerp8(z.w, ka, kb);
      const float corr = float(k) * ccc_scale;
      const float sum = float(c) + corr;
      const float shifted = sum - 7.0f;
      return shifted * (1.0f / 255.0f);
    }
    const float wf = float(z.w) * (1.0f / 256.0f);
    const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
    const float ga = unorm8_to_float(ka), gb = unorm8_to_float(kb);
    const float d = fb - fa, e = gb - ga;
    const float m = wf * d, n = wf * e;
    const float c = fa + m, k = ga + n;
    return ccc_correct_float(scene.ccc, c, k);
  }
};

Texel composite(const std::vector<TraceSample>& samples, size_t swapped) {
  Texel dst{0, 0, 0, 0};
  for (size_t i = 0; i < samples.size(); ++i)
    dst = blend_premultiplied_over(i == swapped ? samples[i].original_tf : samples[i].tf, dst);
  return dst;
}

}  // namespace

PixelTrace trace_pixel(const Scene& scene, const FrameVolume& volume, uint32_t px, uint32_t py,
                       std::span<const uint8_t> original) {
  if (px >= scene.width || py >= scene.height)
    throw std::invalid_argument("trace_pixel: pixel (" + std::to_string(px) + ", " + std::to_string(py) +
                                ") is outside the " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                                " viewport");
  if (volume.extent != scene.volume)
    throw std::invalid_argument("trace_pixel: the volume is " + volume.extent.to_string() + ", the scene's " +
                                scene.volume.to_string());
  if (volume.texels.size() != volume.texture.voxels() * volume.channels)
    throw std::invalid_argument("trace_pixel: the frame volume's texel count does not match its size");
  if (!original.empty() && original.size() != scene.volume.voxels())
    throw std::invalid_argument("trace_pixel: the original step has " + std::to_string(original.size()) +
                                " voxels, the scene's volume " + std::to_string(scene.volume.voxels()));
  const SliceGeometry g = slice_geometry(scene);
  const TraceSampler smp(scene, volume);
  std::optional<FrameVolume> orig_vol;
  std::optional<TraceSampler> orig_smp;
  if (!original.empty()) {
    orig_vol = frame_volume_raw(scene.volume, original);
    orig_smp.emplace(scene, *orig_vol);
  }
  PixelTrace t;
  t.px = px;
  t.py = py;
  t.has_original = orig_smp.has_value();
  Texel dst{0, 0, 0, 0}, odst{0, 0, 0, 0};
  for (uint32_t k = 0; k < g.slices.size(); ++k) {  // every slice, as the GL path draws them
    const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
    if (!inside_volume(v)) continue;
    TraceSample s;
    s.slice = k;
    s.v = v;
    s.value = smp.value(v, s);
    s.tf = transfer_lookup_fast(scene.transfer.data(), s.value);
    dst = blend_premultiplied_over(s.tf, dst);
    s.dst = dst;
    if (orig_smp) {
      TraceSample scratch;  // the raw model's taps; the trace reports the rendered volume's
      s.original_value = orig_smp->value(v, scratch);
      s.original_tf = transfer_lookup_fast(scene.transfer.data(), s.original_value);
      odst = blend_premultiplied_over(s.original_tf, odst);
    }
    t.samples.push_back(s);
  }
  t.final_colour = dst;
  t.original_colour = odst;
  if (t.has_original)
    for (size_t i = 0; i < t.samples.size(); ++i) {
      const Texel c = composite(t.samples, i);
      for (int ch = 0; ch < 4; ++ch) t.samples[i].contribution[ch] = int32_t(dst[ch]) - int32_t(c[ch]);
    }
  return t;
}

}  // namespace pvtc::reference
