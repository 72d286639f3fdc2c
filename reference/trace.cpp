#include "reference/trace.h"

#include <stdexcept>
#include <string>

#include "reference/blend.h"
#include "reference/fast_taps.h"
#include "reference/sample_fetch.h"

namespace pvtc::reference {
namespace {

// One sample through render_frame()'s own per-sample arithmetic (sample_fetch.h), recording its taps.
float traced_value(const SampleFetch& fetch, Format f, const Vec3f& v, TraceSample& s) {
  const SampleTaps t = fetch.taps(f, v);
  const Taps &x = t.x, &y = t.y, &z = t.z;
  for (int l = 0; l < 2; ++l)
    for (int q = 0; q < 4; ++q) s.taps[size_t(l * 4 + q)] = {q & 1 ? x.i1 : x.i0, q & 2 ? y.i1 : y.i0, l ? z.i1 : z.i0};
  s.weights = {x.w, y.w, z.w};
  s.block = {(x.w >= 128 ? x.i1 : x.i0) / 4, (y.w >= 128 ? y.i1 : y.i0) / 4, z.w >= 128 ? z.i1 : z.i0};
  return fetch.value(f, t);
}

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
  const SampleFetch fetch(scene, volume);
  std::optional<FrameVolume> orig_vol;
  std::optional<SampleFetch> orig_fetch;
  if (!original.empty()) {
    orig_vol = frame_volume_raw(scene.volume, original);
    orig_fetch.emplace(scene, *orig_vol);
  }
  PixelTrace t;
  t.px = px;
  t.py = py;
  t.has_original = orig_fetch.has_value();
  Texel dst{0, 0, 0, 0}, odst{0, 0, 0, 0};
  for (uint32_t k = 0; k < g.slices.size(); ++k) {  // every slice, as the GL path draws them
    const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
    if (!inside_volume(v)) continue;
    TraceSample s;
    s.slice = k;
    s.v = v;
    s.value = traced_value(fetch, volume.format, v, s);
    s.tf = transfer_lookup_fast(scene.transfer.data(), s.value);
    dst = blend_premultiplied_over(s.tf, dst);
    s.dst = dst;
    if (orig_fetch) {
      TraceSample scratch;  // the raw model's taps; the trace reports the rendered volume's
      s.original_value = traced_value(*orig_fetch, Format::Raw, v, scratch);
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
