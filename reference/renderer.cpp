#include "reference/renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "codec/block_decode.h"
#include "codec/ccc.h"
#include "reference/blend.h"
#include "reference/embree_range.h"
#include "reference/fast_taps.h"
#include "reference/output_conversion.h"
#include "reference/transfer_table.h"
#include "util/error.h"

namespace pvtc::reference {

FrameVolume frame_volume_raw(Extent3 extent, std::span<const uint8_t> voxels) {
  if (voxels.size() != extent.voxels())
    throw std::invalid_argument("frame_volume_raw: " + std::to_string(voxels.size()) + " voxels for a " +
                                extent.to_string() + " volume");
  FrameVolume f;
  f.format = Format::Raw;
  f.extent = f.texture = extent;
  f.channels = 1;
  f.texels.assign(voxels.begin(), voxels.end());
  return f;
}

FrameVolume frame_volume_texels(Format format, Extent3 extent, std::span<const Rgba8> texels, uint32_t channel) {
  FrameVolume f;
  f.format = format;
  f.extent = extent;
  f.texture = padded_extent(format, extent);
  if (texels.size() != f.texture.voxels())
    throw std::invalid_argument("frame_volume_texels: " + std::to_string(texels.size()) + " texels for a " +
                                f.texture.to_string() + " texture");
  if (channel >= format_info(format).steps_per_group)
    throw std::invalid_argument("frame_volume_texels: channel " + std::to_string(channel) + " of a " +
                                std::string(to_string(format)) + " group");
  f.channels = format == Format::EPVTC ? 2 : 1;
  f.texels.resize(texels.size() * f.channels);
  for (size_t i = 0; i < texels.size(); ++i) {
    const Rgba8& t = texels[i];
    f.texels[i * f.channels] = channel == 0 ? t.r : channel == 1 ? t.g : t.b;
    if (f.channels == 2) f.texels[i * 2 + 1] = t.a;
  }
  return f;
}

FrameVolume frame_volume_group(Format format, Extent3 extent, std::span<const uint8_t> payload, uint32_t channel,
                               DecodeProfile profile) {
  if (format == Format::Raw) {
    if (channel != 0) throw std::invalid_argument("frame_volume_group: raw groups hold one step");
    return frame_volume_raw(extent, payload);
  }
  const std::vector<Rgba8> texels = decode_group_texels(format, extent, payload, profile);
  return frame_volume_texels(format, extent, texels, channel);
}

// The fp32 samples of v = (base_k + x) + y differ from the exact affine function of k, computed here in
// double from base_0, base_{n−1}, du and dv, by a few ulps of values below 4 (each fp32 base_k is within
// half an ulp of its double, and v takes three rounded operations): well below kMargin.
namespace {
constexpr double kMargin = 1e-5;
}

AnalyticSliceRanges::AnalyticSliceRanges(const SliceGeometry& g) : slices_(uint32_t(g.slices.size())) {
  for (int a = 0; a < 3; ++a) {
    base_[a] = g.slices.front().base[a];
    dk_[a] = slices_ > 1 ? (double(g.slices.back().base[a]) - base_[a]) / (slices_ - 1) : 0.0;
    du_[a] = g.du[a];
    dv_[a] = g.dv[a];
  }
}

SliceRange AnalyticSliceRanges::operator()(uint32_t px, uint32_t py) const {
  const double fx = px + 0.5, fy = py + 0.5;
  double lo = 0, hi = double(slices_) - 1;
  for (int a = 0; a < 3; ++a) {
    const double c = base_[a] + fx * du_[a] + fy * dv_[a];
    if (dk_[a] == 0) {
      if (c < -kMargin || c > 1 + kMargin) return {0, 0};
      continue;
    }
    double k0 = (-kMargin - c) / dk_[a], k1 = (1 + kMargin - c) / dk_[a];
    if (k0 > k1) std::swap(k0, k1);
    lo = std::max(lo, k0);
    hi = std::min(hi, k1);
  }
  if (!(lo <= hi)) return {0, 0};
  // Widen by a slice either way against the rounding of the divisions themselves.
  const double first = std::max(0.0, std::floor(lo) - 1), last = std::min(double(slices_), std::ceil(hi) + 2);
  if (first >= last) return {0, 0};
  return {uint32_t(first), uint32_t(last)};
}

namespace {

// Bricks of the texture whose samples can only reach all-zero transfer-function entries.
constexpr uint32_t kBrick = 8;

struct EmptyBricks {
  uint32_t nx = 0, ny = 0, nz = 0;
  std::vector<uint8_t> empty;  // 1: every sample with its first taps in the brick is (0, 0, 0, 0)
  bool any = false;
  bool at(int32_t i, int32_t j, int32_t k) const {
    return empty[(size_t(uint32_t(k) / kBrick) * ny + uint32_t(j) / kBrick) * nx + uint32_t(i) / kBrick];
  }
};

EmptyBricks empty_bricks(const Scene& scene, const FrameVolume& vol) {
  EmptyBricks b;
  const Extent3 t = vol.texture;
  b.nx = (t.x + kBrick - 1) / kBrick;
  b.ny = (t.y + kBrick - 1) / kBrick;
  b.nz = (t.z + kBrick - 1) / kBrick;
  b.empty.assign(size_t(b.nx) * b.ny * b.nz, 0);
  // nonzero[i]: entries 0..i−1 that are not (0, 0, 0, 0).
  std::array<int, kTransferTableSize + 1> nonzero{};
  for (uint32_t i = 0; i < kTransferTableSize; ++i) {
    const Texel& e = scene.transfer[i];
    nonzero[i + 1] = nonzero[i] + (e[0] | e[1] | e[2] | e[3] ? 1 : 0);
  }
  // The largest CCC offset in 8-bit units: k·15/255 − 7 ≤ 8 (exact), k/16 − 7 ≤ 8.94 (thesis).
  const double max_offset = vol.format != Format::EPVTC ? 0 : scene.ccc == CccFormula::Exact ? 8.0 : 255.0 / 16 - 7;
  const double min_offset = vol.format != Format::EPVTC ? 0 : -7.0;
  tbb::parallel_for(uint32_t(0), b.nz, [&](uint32_t bz) {
    for (uint32_t by = 0; by < b.ny; ++by)
      for (uint32_t bx = 0; bx < b.nx; ++bx) {
        int cmin = 255, cmax = 0;
        for (uint32_t z = bz * kBrick; z <= std::min(bz * kBrick + kBrick, t.z - 1); ++z)
          for (uint32_t y = by * kBrick; y <= std::min(by * kBrick + kBrick, t.y - 1); ++y)
            for (uint32_t x = bx * kBrick; x <= std::min(bx * kBrick + kBrick, t.x - 1); ++x) {
              const int c = vol.texels[t.index(x, y, z) * vol.channels];
              cmin = std::min(cmin, c);
              cmax = std::max(cmax, c);
            }
        // Filtering stays within the taps' range; the correction adds at most [min_offset, max_offset];
        // the lookup reads entries around value·255 − 0.5. Two entries of margin cover every rounding.
        const int lo = std::max(0, int(std::floor(cmin + min_offset)) - 2);
        const int hi = std::min(int(kTransferTableSize) - 1, int(std::ceil(cmax + max_offset)) + 2);
        const bool empty = lo > hi || nonzero[hi + 1] - nonzero[lo] == 0;
        b.empty[(size_t(bz) * b.ny + by) * b.nx + bx] = empty;
      }
  });
  b.any = std::find(b.empty.begin(), b.empty.end(), 1) != b.empty.end();
  return b;
}

struct Sampler {
  const Scene& scene;
  const FrameVolume& vol;
  const EmptyBricks& bricks;
  bool skip_empty;
  // Texture taps scales (fp32(size · 256)) and the PVTC x/y coordinate scale (true / padded size).
  float xs, ys, zs, sx, sy, ccc_scale, ccc_bias;
  int32_t tx, ty, tz;
  bool fixed_layers;

  Sampler(const Scene& s, const FrameVolume& v, const EmptyBricks& b, bool skip)
      : scene(s), vol(v), bricks(b), skip_empty(skip && b.any) {
    tx = int32_t(v.texture.x);
    ty = int32_t(v.texture.y);
    tz = int32_t(v.texture.z);
    xs = float(v.texture.x) * 256.0f;
    ys = float(v.texture.y) * 256.0f;
    zs = float(v.texture.z) * 256.0f;
    sx = float(double(v.extent.x) / v.texture.x);
    sy = float(double(v.extent.y) / v.texture.y);
    ccc_scale = s.ccc == CccFormula::Exact ? float(15.0 / 255.0) : 1.0f / 16.0f;
    ccc_bias = float(7.0 / 255.0);
    fixed_layers = s.layers == LayerInterpolation::Fixed8;
    const bool raw = v.format == Format::Raw;
    region = {double(v.texture.x) * (raw ? 1.0 : double(sx)), double(v.texture.y) * (raw ? 1.0 : double(sy)),
              double(v.texture.z)};
  }
  std::array<double, 3> region;  // per axis: texture size × the coordinate's scale (v → t·size)

  const uint8_t* at(int32_t i, int32_t j, int32_t k) const {
    return vol.texels.data() + ((size_t(k) * uint32_t(ty) + uint32_t(j)) * uint32_t(tx) + uint32_t(i)) * vol.channels;
  }

  // Bilinear in layer k, channel ch, x then y (fixed_point_filter.cpp sample_bilinear).
  uint8_t bilinear(const Taps& x, const Taps& y, int32_t k, uint32_t ch) const {
    const uint8_t r0 = lerp8(x.w, at(x.i0, y.i0, k)[ch], at(x.i1, y.i0, k)[ch]);
    const uint8_t r1 = lerp8(x.w, at(x.i0, y.i1, k)[ch], at(x.i1, y.i1, k)[ch]);
    return lerp8(y.w, r0, r1);
  }

  // The value the shader feeds to the transfer function; false if the sample is provably (0, 0, 0, 0).
  // How far the next slices provably sample inside brick (bi, bj, bk) too. Along each axis a texture
  // coordinate t·size in [L + 0.5 + ε, L + B + 0.5 − ε] (L = b·B) has its first tap in L..L + B − 1 whatever
  // the fp32 rounding of v (ε = 0.01 texel, far above it): on the ray c + k·dk (double) that is a k interval.
  // Returns k_last >= k such that every slice in (k, k_last] lies in every axis' interval (one slice of
  // margin each side against the divisions' rounding), or k when there is none.
  uint32_t brick_last_slice(const std::array<double, 3>& c, const std::array<double, 3>& dk, uint32_t k,
                            const int32_t b[3], uint32_t slices) const {
    constexpr double eps = 0.01;
    double lo = -1e300, hi = double(slices) - 1;
    for (int a = 0; a < 3; ++a) {
      const double lo_t = (double(b[a]) * kBrick + 0.5 + eps) / region[a];
      const double hi_t = (double(b[a]) * kBrick + kBrick + 0.5 - eps) / region[a];
      if (dk[a] == 0) {
        if (c[a] < lo_t || c[a] > hi_t) return k;
        continue;
      }
      double k0 = (lo_t - c[a]) / dk[a], k1 = (hi_t - c[a]) / dk[a];
      if (k0 > k1) std::swap(k0, k1);
      lo = std::max(lo, k0);
      hi = std::min(hi, k1);
    }
    const double last = std::floor(hi) - 1;
    if (!(double(k) + 1 >= std::ceil(lo) + 1) || !(last > double(k))) return k;
    return uint32_t(last);
  }

  template <Format F>
  bool value(const Vec3f& v, float& out, int32_t brick[3]) const {
    Taps x, y;
    if constexpr (F == Format::Raw) {
      x = clamp_taps(v[0], xs, tx);
      y = clamp_taps(v[1], ys, ty);
    } else {
      const float st0 = v[0] * sx, st1 = v[1] * sy;
      x = clamp_taps(st0, xs, tx);
      y = clamp_taps(st1, ys, ty);
    }
    const Taps z = clamp_taps(v[2], zs, tz);
    if (skip_empty && bricks.at(x.i0, y.i0, z.i0)) {
      brick[0] = x.i0 / int32_t(kBrick);
      brick[1] = y.i0 / int32_t(kBrick);
      brick[2] = z.i0 / int32_t(kBrick);
      return false;
    }
    const uint8_t a = bilinear(x, y, z.i0, 0), b = bilinear(x, y, z.i1, 0);
    if constexpr (F == Format::Raw) {
      out = unorm8_to_float(lerp8(z.w, a, b));
    } else if constexpr (F == Format::PVTC) {
      if (fixed_layers) {
        out = float(lerp8(z.w, a, b)) * (1.0f / 255.0f);
      } else {
        const float wf = float(z.w) * (1.0f / 256.0f);
        const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
        const float d = fb - fa;
        const float m = wf * d;
        out = fa + m;
      }
    } else {
      const uint8_t ka = bilinear(x, y, z.i0, 1), kb = bilinear(x, y, z.i1, 1);
      if (fixed_layers) {
        const int c = lerp8(z.w, a, b), k = lerp8(z.w, ka, kb);
        const float corr = float(k) * ccc_scale;
        const float sum = float(c) + corr;
        const float shifted = sum - 7.0f;
        out = shifted * (1.0f / 255.0f);
      } else {
        const float wf = float(z.w) * (1.0f / 256.0f);
        const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
        const float ga = unorm8_to_float(ka), gb = unorm8_to_float(kb);
        const float d = fb - fa, e = gb - ga;
        const float m = wf * d, n = wf * e;
        const float c = fa + m, k = ga + n;
        out = ccc_correct_float(scene.ccc, c, k);
      }
    }
    return true;
  }
};

template <Format F, typename Ranges>
void render_tiles(const Scene& scene, const SliceGeometry& g, const Sampler& smp, const Ranges& ranges,
                  std::vector<uint8_t>& img) {
  const Texel* table = scene.transfer.data();
  tbb::parallel_for(tbb::blocked_range2d<uint32_t>(0, scene.height, 16, 0, scene.width, 16),
                    [&](const tbb::blocked_range2d<uint32_t>& r) {
    for (uint32_t py = r.rows().begin(); py < r.rows().end(); ++py)
      for (uint32_t px = r.cols().begin(); px < r.cols().end(); ++px) {
        const SliceRange range = ranges(px, py);
        // The shader's x = fx·du and y = fy·dv do not depend on the slice.
        const float fx = float(px) + 0.5f, fy = float(py) + 0.5f;
        const Vec3f xu{fx * g.du[0], fx * g.du[1], fx * g.du[2]};
        const Vec3f yv{fy * g.dv[0], fy * g.dv[1], fy * g.dv[2]};
        // The ray through the slices' samples as an affine function of k, in double (for brick skipping).
        std::array<double, 3> c, dk;
        for (int a = 0; a < 3; ++a) {
          c[a] = double(g.slices.front().base[a]) + double(fx) * g.du[a] + double(fy) * g.dv[a];
          dk[a] = g.slices.size() > 1
                      ? (double(g.slices.back().base[a]) - g.slices.front().base[a]) / double(g.slices.size() - 1)
                      : 0.0;
        }
        Texel dst{0, 0, 0, 0};
        for (uint32_t k = range.first; k < range.last; ++k) {
          const Vec3f& b = g.slices[k].base;
          Vec3f v;
          for (int a = 0; a < 3; ++a) {
            const float s = b[a] + xu[a];
            v[a] = s + yv[a];
          }
          if (!inside_volume(v)) continue;
          float value;
          int32_t brick[3];
          if (!smp.value<F>(v, value, brick)) {  // src (0, 0, 0, 0): dst unchanged; so are the next slices
            k = smp.brick_last_slice(c, dk, k, brick, uint32_t(g.slices.size()));  // in the same empty brick
            continue;
          }
          dst = blend_premultiplied_over(transfer_lookup_fast(table, value), dst);
        }
        std::copy(dst.begin(), dst.end(), img.begin() + (size_t(py) * scene.width + px) * 4);
      }
  });
}

struct AllSlices {
  uint32_t n;
  SliceRange operator()(uint32_t, uint32_t) const { return {0, n}; }
};

template <typename Ranges>
void render_format(const Scene& scene, const SliceGeometry& g, const Sampler& smp, const Ranges& ranges,
                   std::vector<uint8_t>& img) {
  switch (smp.vol.format) {
    case Format::Raw: return render_tiles<Format::Raw>(scene, g, smp, ranges, img);
    case Format::PVTC: return render_tiles<Format::PVTC>(scene, g, smp, ranges, img);
    case Format::EPVTC: return render_tiles<Format::EPVTC>(scene, g, smp, ranges, img);
  }
}

}  // namespace

std::vector<uint8_t> render_frame(const Scene& scene, const FrameVolume& volume, const RenderOptions& opt) {
  if (scene.framebuffer != FramebufferFormat::RGBA8)
    throw UnsupportedError("the reference renderer writes RGBA8 framebuffers only (asked for " +
                           std::string(to_string(scene.framebuffer)) + ")");
  if (volume.extent != scene.volume)
    throw std::invalid_argument("render_frame: the volume is " + volume.extent.to_string() + ", the scene's " +
                                scene.volume.to_string());
  if (volume.texels.size() != volume.texture.voxels() * volume.channels)
    throw std::invalid_argument("render_frame: the frame volume's texel count does not match its size");
  const SliceGeometry g = slice_geometry(scene);
  const EmptyBricks bricks = opt.skip_empty ? empty_bricks(scene, volume) : EmptyBricks{};
  const Sampler smp(scene, volume, bricks, opt.skip_empty);
  std::vector<uint8_t> img(size_t(scene.width) * scene.height * 4, 0);
  switch (opt.range) {
    case SliceRangeMethod::All: render_format(scene, g, smp, AllSlices{uint32_t(g.slices.size())}, img); break;
    case SliceRangeMethod::Analytic: render_format(scene, g, smp, AnalyticSliceRanges(g), img); break;
    case SliceRangeMethod::Embree: render_format(scene, g, smp, EmbreeSliceRanges(g), img); break;
  }
  return img;
}

}  // namespace pvtc::reference
