#include "reference/linearity.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "codec/ccc.h"
#include "reference/exact_filter.h"
#include "reference/fixed8_filter.h"
#include "reference/renderer.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

void DifferenceStats::add(double d) {
  ++samples;
  sum += d;
  max = std::max(max, d);
  size_t b = 0;
  while (b < std::size(kEdges) && d > kEdges[b]) ++b;
  ++bins[b];
}

void DifferenceStats::merge(const DifferenceStats& o) {
  samples += o.samples;
  sum += o.sum;
  max = std::max(max, o.max);
  for (size_t i = 0; i < bins.size(); ++i) bins[i] += o.bins[i];
}

LinearityReport measure_linearity(const Scene& scene, Extent3 extent, std::span<const Rgba8> texels, uint32_t channel) {
  const Extent3 p = padded_extent(Format::EPVTC, extent);
  if (texels.size() != p.voxels()) throw std::invalid_argument("measure_linearity: texel count does not match");
  if (channel > 2) throw std::invalid_argument("measure_linearity: channel must be 0..2");
  // The texels corrected before filtering: channel ← ccc_correct8(channel, alpha / 17).
  std::vector<Rgba8> corrected(texels.begin(), texels.end());
  for (Rgba8& t : corrected) {
    uint8_t* c = channel == 0 ? &t.r : channel == 1 ? &t.g : &t.b;
    *c = ccc_correct8(scene.ccc, *c, t.a / 17);
  }
  const TextureView raw{&texels.data()->r, 4, p.x, p.y, p.z};
  const TextureView cor{&corrected.data()->r, 4, p.x, p.y, p.z};
  const double scale = ccc_scale(scene.ccc);  // LSB per 8-bit alpha unit
  const float sx = float(double(extent.x) / p.x), sy = float(double(extent.y) / p.y);
  const SliceGeometry g = slice_geometry(scene);

  LinearityReport rep;
  std::mutex m;
  tbb::parallel_for(uint32_t(0), scene.height, [&](uint32_t py) {
    DifferenceStats f8, ff;
    for (uint32_t px = 0; px < scene.width; ++px)
      for (const SliceFrame& s : g.slices) {
        const Vec3f v = volume_coordinate(s, g.du, g.dv, px, py);
        if (!inside_volume(v)) continue;
        const float st0 = v[0] * sx, st1 = v[1] * sy;
        const AxisTaps z = linear_taps(v[2], extent.z, Wrap::ClampToEdge);
        const Texel a = sample_bilinear(raw, st0, st1, uint32_t(z.i0), Wrap::ClampToEdge);
        const Texel b = sample_bilinear(raw, st0, st1, uint32_t(z.i1), Wrap::ClampToEdge);
        // The transfer function's CLAMP_TO_EDGE clamps a filtered-then-corrected value to [0, 255] LSB, so
        // it is compared after that clamp (else background texels at 0 with k < 7 dominate).
        const double ftc8 = std::clamp(
            lerp_fixed(z.w, a[channel], b[channel]) + lerp_fixed(z.w, a[3], b[3]) * scale - kCccBias8, 0.0, 255.0);
        const Texel ca = sample_bilinear(cor, st0, st1, uint32_t(z.i0), Wrap::ClampToEdge);
        const Texel cb = sample_bilinear(cor, st0, st1, uint32_t(z.i1), Wrap::ClampToEdge);
        const double ctf8 = lerp_fixed(z.w, ca[channel], cb[channel]);
        f8.add(std::abs(ftc8 - ctf8));
        const FloatTexel fr = sample_trilinear_float(raw, st0, st1, v[2], Wrap::ClampToEdge);
        const FloatTexel fc = sample_trilinear_float(cor, st0, st1, v[2], Wrap::ClampToEdge);
        ff.add(std::abs(std::clamp(fr[channel] + fr[3] * scale - kCccBias8, 0.0, 255.0) - fc[channel]));
      }
    std::lock_guard<std::mutex> lock(m);
    rep.fixed8.merge(f8);
    rep.float_model.merge(ff);
  });

  const auto ftc = render_frame(scene, frame_volume_texels(Format::EPVTC, extent, texels, channel));
  const auto ctf = render_frame(scene, frame_volume_texels(Format::PVTC, extent, corrected, channel));
  rep.pixels = uint64_t(scene.width) * scene.height;
  for (size_t i = 0; i < ftc.size(); i += 4) {
    bool differs = false;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(ftc[i + c]) - int(ctf[i + c]));
      rep.max_channel_diff = std::max(rep.max_channel_diff, d);
      differs |= d != 0;
    }
    rep.differing_pixels += differs;
  }
  return rep;
}

}  // namespace pvtc::reference
