#include "reference/trace.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "reference/pipeline.h"
#include "reference/sample_fetch.h"

namespace pvtc::reference {
namespace {

Texel3 coord(const TapCoord& c) { return {c.x, c.y, c.z}; }

// Records what ShaderSampler::value reports of one sample into its trace row.
struct TraceRecord {
  TraceSample& s;
  void reads(const std::array<TapCoord, 8>& r) {
    for (size_t i = 0; i < 8; ++i) s.reads[i] = coord(r[i]);
  }
  void filtered(int a, int b, int ka, int kb) { s.filtered = {uint8_t(a), uint8_t(b), uint8_t(ka), uint8_t(kb)}; }
  void interpolated(int c) { s.interpolated = uint32_t(c); }
};

// One sample through render_frame()'s own per-sample arithmetic, recording its taps.
template <class Fetch>
float traced_value(const Fetch& fetch, Format f, const Vec3f& v, TraceSample& s) {
  using Filter = typename Fetch::FilterModel;
  const typename Fetch::TapSet t = fetch.taps(f, v);
  // z: the 3D texture's taps (raw, the filter's weight) or the shader's layers (its 8-bit weight).
  const bool raw = f == Format::Raw;
  const Taps& layers = Filter::layers(t);
  const int32_t z0 = raw ? t.z.i0 : layers.i0, z1 = raw ? t.z.i1 : layers.i1;
  const float wz = raw ? Filter::weight(t.z) : float(layers.w) * (1.0f / 256.0f);
  s.weights = {Filter::weight(t.x), Filter::weight(t.y), wz};
  for (int l = 0; l < 2; ++l)
    for (int q = 0; q < 4; ++q)
      s.taps[size_t(l * 4 + q)] = {q & 1 ? t.x.i1 : t.x.i0, q & 2 ? t.y.i1 : t.y.i0, l ? z1 : z0};
  s.reads = s.taps;
  // A raw volume's "block" is the 4×4 one an S3TC encoding of it would use; a block format's is its footprint's.
  const Footprint fp = raw ? Footprint{4, 4, 1} : format_info(f).block;
  const int32_t bz = s.weights[2] >= 0.5f ? z1 : z0;
  s.block = {(s.weights[0] >= 0.5f ? t.x.i1 : t.x.i0) / int32_t(fp.x),
             (s.weights[1] >= 0.5f ? t.y.i1 : t.y.i0) / int32_t(fp.y), bz / int32_t(fp.z)};
  const float value = fetch.value(f, t, TraceRecord{s});
  s.defect = s.reads != s.taps;
  return value;
}

template <class Pipeline>
PixelTrace trace_with(const Scene& scene, const FrameVolume& volume, uint32_t px, uint32_t py,
                      std::span<const uint8_t> original, const DriverModel& model) {
  using Source = typename Pipeline::Source;
  using Dest = typename Pipeline::Dest;
  const SliceGeometry g = slice_geometry(scene);
  const typename Pipeline::Fetch fetch(scene, volume, model.defects);
  std::optional<FrameVolume> orig_vol;
  std::optional<typename Pipeline::Fetch> orig_fetch;
  if (!original.empty()) {
    orig_vol = frame_volume_raw(scene.volume, original);
    orig_fetch.emplace(scene, *orig_vol, model.defects);
  }
  const Texel* table = scene.transfer.data();
  PixelTrace t;
  t.px = px;
  t.py = py;
  t.model = model.describe();
  t.has_original = orig_fetch.has_value();
  std::vector<Source> tf, original_tf;  // the lookups as the pipeline blends them
  Dest dst = Pipeline::clear_dest(), odst = Pipeline::clear_dest();
  for (uint32_t k = 0; k < g.slices.size(); ++k) {  // every slice, as the GL path draws them
    const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
    if (!inside_volume(v)) continue;
    TraceSample s;
    s.slice = k;
    s.v = v;
    s.value = traced_value(fetch, volume.format, v, s);
    tf.push_back(Pipeline::lookup(table, s.value));
    s.tf = Pipeline::shown(tf.back());
    dst = Pipeline::blend(tf.back(), dst);
    s.dst = Pipeline::stored(dst);
    if (orig_fetch) {
      TraceSample scratch;  // the raw model's taps; the trace reports the rendered volume's
      s.original_value = traced_value(*orig_fetch, Format::Raw, v, scratch);
      original_tf.push_back(Pipeline::lookup(table, s.original_value));
      s.original_tf = Pipeline::shown(original_tf.back());
      odst = Pipeline::blend(original_tf.back(), odst);
    }
    t.samples.push_back(s);
  }
  t.final_colour = Pipeline::stored(dst);
  t.original_colour = Pipeline::stored(odst);
  if (t.has_original)
    for (size_t i = 0; i < t.samples.size(); ++i) {  // the frame with sample i alone from the original
      Dest d = Pipeline::clear_dest();
      for (size_t j = 0; j < t.samples.size(); ++j) d = Pipeline::blend(j == i ? original_tf[j] : tf[j], d);
      const Texel c = Pipeline::stored(d);
      for (int ch = 0; ch < 4; ++ch) t.samples[i].contribution[ch] = int32_t(t.final_colour[ch]) - int32_t(c[ch]);
    }
  return t;
}

}  // namespace

PixelTrace trace_pixel(const Scene& scene, const FrameVolume& volume, uint32_t px, uint32_t py,
                       std::span<const uint8_t> original, const DriverModel& model) {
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
  switch (pipeline_kind(model)) {
    case PipelineKind::Float32:
      return trace_with<Float32Pipeline>(scene, volume, px, py, original, model);
    case PipelineKind::Fixed8:
      break;
  }
  return trace_with<Fixed8Pipeline>(scene, volume, px, py, original, model);
}

}  // namespace pvtc::reference
