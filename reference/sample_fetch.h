// The per-sample arithmetic of the GL slice shader, written once for every filter model: a volume
// coordinate's texture taps (ShaderSampler::taps) and the value the transfer function is looked up at
// (ShaderSampler::value), for render_frame(), trace_pixel() and the conformance readout check alike.
// Raw: hardware trilinear on the R8 3D texture. PVTC / E-PVTC: st = v.xy · fp32(true/padded), bilinear per
// layer (x, then y), then the shader's layer interpolation (fixed8: lerp8 of to8 of the two results; float:
// a + fp32(w/256)·(b − a) on the two results as floats) and, for E-PVTC, the CCC correction after filtering.
// What the texture unit does is the filter policy (Fixed8Filter: llvmpipe; Float32Filter: softpipe); the
// shader's own arithmetic (coordinates, layer weights, to8 = RNE(fp32(x · 255)), the CCC) is the same GLSL
// on every driver, so it is written here once. The format is a template parameter so that the renderer's
// inner loop has no branch on it.
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

#include "codec/ccc.h"
#include "codec/format.h"
#include "reference/driver_defect.h"
#include "reference/fast_taps.h"
#include "reference/float32_filter.h"
#include "reference/output_conversion.h"
#include "reference/packet_loop.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"
#include "reference/softpipe_tile_cache.h"

namespace pvtc::reference {

// FilterModel::Fixed8 (llvmpipe, SPEC §7): 8-bit weights, every lerp rounded to 8 bits; a result k reaches
// the shader as k · fp32(1/255).
struct Fixed8Filter {
  using Axis = Taps;
  using Value = uint8_t;
  struct TapSet {
    Taps x, y, z;  // z: the 3D texture's (raw) or the shader's layers (PVTC / E-PVTC)
  };
  static Axis axis(float s, float scale256, int32_t size) { return clamp_taps(s, scale256, size); }
  static const Taps& layers(const TapSet& t) { return t.z; }
  static Taps& layers(TapSet& t) { return t.z; }
  static Value texel(uint8_t k) { return k; }
  static Value lerp(uint32_t w, Value a, Value b) { return lerp8(w, a, b); }
  static int to8(Value v) { return v; }
  static float to_float(Value v) { return unorm8_to_float(v); }
  static float weight(const Axis& a) { return float(a.w) * (1.0f / 256.0f); }
};

// FilterModel::Float32 (softpipe, SPEC §11; float32_filter.h): fp32 weights and lerps on k · fp32(1/255).
struct Float32Filter {
  using Axis = FloatTaps;
  using Value = float;
  struct TapSet {
    FloatTaps x, y, z;  // z: the 3D texture's (raw)
    Taps layer;         // PVTC / E-PVTC: the shader's 8-bit layer interpolation
  };
  static Axis axis(float s, float, int32_t size) { return float_taps_clamp(s, size); }
  static const Taps& layers(const TapSet& t) { return t.layer; }
  static Taps& layers(TapSet& t) { return t.layer; }
  static Value texel(uint8_t k) { return unorm8_to_float(k); }
  static Value lerp(float w, Value a, Value b) { return lerp_f32(w, a, b); }
  // The shader's to8(x) = int(round(x · 255.0)); GLSL round() is roundEven in Mesa.
  static int to8(Value v) { return round_even(v * 255.0f); }
  static float to_float(Value v) { return v; }
  static float weight(const Axis& a) { return a.w; }
};

// What value() reports of a sample to a caller that records it (trace_pixel); the renderer's NoRecord
// compiles to nothing.
struct NoRecord {
  void reads(const std::array<TapCoord, 8>&) {}  // raw: the texels the eight taps read
  void filtered(int, int, int, int) {}           // arrays: to8 of layers i0, i1, then their alpha
  void interpolated(int) {}                      // arrays, fixed8 layers: the 8-bit layer mix
};

template <class Filter>
class ShaderSampler {
 public:
  using FilterModel = Filter;
  using TapSet = typename Filter::TapSet;

  // `defects`: the driver row's defects; those that act on this filter's fetches are applied.
  ShaderSampler(const Scene& scene, const FrameVolume& vol, DefectSet defects = {})
      : ShaderSampler(scene, vol.view(), defects) {}
  ShaderSampler(const Scene& scene, const FrameTexels& vol, DefectSet defects = {})
      : texels_(vol.data),
        ccc_(scene.ccc),
        fixed_layers_(scene.layers == LayerInterpolation::Fixed8),
        stale_tiles_(defects.has(DefectId::SoftpipeStaleTile3d)) {
    tx_ = int32_t(vol.texture.x);
    ty_ = int32_t(vol.texture.y);
    tz_ = int32_t(vol.texture.z);
    xs_ = float(vol.texture.x) * 256.0f;
    ys_ = float(vol.texture.y) * 256.0f;
    zs_ = float(vol.texture.z) * 256.0f;
    sx_ = float(double(vol.extent.x) / vol.texture.x);
    sy_ = float(double(vol.extent.y) / vol.texture.y);
  }

  // The fetch's constants and whether it is the plain fixed8 fetch (no defect, 8-bit layer mixing), for the
  // packet loop (packet_loop.h), which draws only that.
  bool describe(PacketFrame& f) const {
    f.size[0] = tx_;
    f.size[1] = ty_;
    f.size[2] = tz_;
    f.tap_scale[0] = xs_;
    f.tap_scale[1] = ys_;
    f.tap_scale[2] = zs_;
    f.st_scale[0] = sx_;
    f.st_scale[1] = sy_;
    return std::is_same_v<Filter, Fixed8Filter> && fixed_layers_ && !stale_tiles_;
  }

  // The value the shader looks the transfer function up at, from a fixed8 sample's 8-bit result c (for
  // E-PVTC with the 8-bit mix a of the CCC alpha): what value<F>() returns for it.
  template <Format F>
  float fixed8_value(int c, int a) const {
    if constexpr (F == Format::EPVTC) return ccc_correct_fixed8(ccc_, c, a);
    return unorm8_to_float(uint8_t(c));
  }

  // Texture coordinate × size per unit of v along each axis, in double: v → taps' t·size (for brick jumps).
  std::array<double, 3> texel_scale(Format f) const {
    const bool raw = f == Format::Raw;
    return {double(tx_) * (raw ? 1.0 : double(sx_)), double(ty_) * (raw ? 1.0 : double(sy_)), double(tz_)};
  }

  // The coordinate the shader hands the texture unit: raw v; PVTC / E-PVTC (st.x, st.y, zs = v.z·Z·256).
  std::array<float, 3> texture_coordinate(Format f, const Vec3f& v) const {
    if (f == Format::Raw) return {v[0], v[1], v[2]};
    return {v[0] * sx_, v[1] * sy_, v[2] * zs_};
  }

  template <Format F>
  TapSet taps(const Vec3f& v) const {
    TapSet t;
    if constexpr (F == Format::Raw) {
      t.x = Filter::axis(v[0], xs_, tx_);
      t.y = Filter::axis(v[1], ys_, ty_);
      t.z = Filter::axis(v[2], zs_, tz_);
    } else {
      const float st0 = v[0] * sx_, st1 = v[1] * sy_;
      t.x = Filter::axis(st0, xs_, tx_);
      t.y = Filter::axis(st1, ys_, ty_);
      Filter::layers(t) = clamp_taps(v[2], zs_, tz_);
    }
    return t;
  }

  template <Format F, class Record = NoRecord>
  float value(const TapSet& t, Record&& rec = {}) const {
    if constexpr (F == Format::Raw) {
      return Filter::to_float(trilinear(t, rec));
    } else {
      constexpr uint32_t C = F == Format::EPVTC ? 2 : 1;  // FrameVolume::channels
      const Taps& l = Filter::layers(t);
      const typename Filter::Value a = bilinear<C>(t.x, t.y, l.i0, 0), b = bilinear<C>(t.x, t.y, l.i1, 0);
      const uint32_t w = l.w;
      if (fixed_layers_) {
        const int ca = Filter::to8(a), cb = Filter::to8(b);
        const int c = lerp8(w, uint8_t(ca), uint8_t(cb));
        rec.interpolated(c);
        if constexpr (F == Format::PVTC) {
          rec.filtered(ca, cb, 255, 255);
          return fixed8_value<F>(c, 255);
        } else {
          const typename Filter::Value ka = bilinear<C>(t.x, t.y, l.i0, 1), kb = bilinear<C>(t.x, t.y, l.i1, 1);
          const int aa = Filter::to8(ka), ab = Filter::to8(kb);
          rec.filtered(ca, cb, aa, ab);
          return fixed8_value<F>(c, lerp8(w, uint8_t(aa), uint8_t(ab)));
        }
      }
      const float wf = float(w) * (1.0f / 256.0f);
      const float c = lerp_f32(wf, Filter::to_float(a), Filter::to_float(b));
      if constexpr (F == Format::PVTC) {
        rec.filtered(Filter::to8(a), Filter::to8(b), 255, 255);
        return c;
      } else {
        const typename Filter::Value ka = bilinear<C>(t.x, t.y, l.i0, 1), kb = bilinear<C>(t.x, t.y, l.i1, 1);
        rec.filtered(Filter::to8(a), Filter::to8(b), Filter::to8(ka), Filter::to8(kb));
        return ccc_correct_float(ccc_, c, lerp_f32(wf, Filter::to_float(ka), Filter::to_float(kb)));
      }
    }
  }

  // The same with the format chosen at run time (trace_pixel, the conformance readout check).
  TapSet taps(Format f, const Vec3f& v) const {
    return f == Format::Raw ? taps<Format::Raw>(v) : taps<Format::PVTC>(v);  // PVTC and E-PVTC share taps
  }
  template <class Record = NoRecord>
  float value(Format f, const TapSet& t, Record&& rec = {}) const {
    switch (f) {
      case Format::Raw:
        return value<Format::Raw>(t, rec);
      case Format::PVTC:
        return value<Format::PVTC>(t, rec);
      case Format::EPVTC:
        return value<Format::EPVTC>(t, rec);
      default:  // ASTC: the step's channel of an 8-bit 2D array, as PVTC (sampled_format.h)
        return value<Format::PVTC>(t, rec);
    }
  }
  float value(Format f, const Vec3f& v) const { return value(f, taps(f, v)); }

 private:
  template <uint32_t C>
  uint8_t at(int32_t i, int32_t j, int32_t k, uint32_t ch) const {
    return texels_[((size_t(k) * uint32_t(ty_) + uint32_t(j)) * uint32_t(tx_) + uint32_t(i)) * C + ch];
  }
  // Bilinear in layer k, channel ch, x then y.
  template <uint32_t C>
  typename Filter::Value bilinear(const typename Filter::Axis& x, const typename Filter::Axis& y, int32_t k,
                                  uint32_t ch) const {
    const auto r0 = Filter::lerp(x.w, Filter::texel(at<C>(x.i0, y.i0, k, ch)), Filter::texel(at<C>(x.i1, y.i0, k, ch)));
    const auto r1 = Filter::lerp(x.w, Filter::texel(at<C>(x.i0, y.i1, k, ch)), Filter::texel(at<C>(x.i1, y.i1, k, ch)));
    return Filter::lerp(y.w, r0, r1);
  }
  // The 3D texture's trilinear fetch: x, then y, then z; under softpipe-3d-stale-tile the taps read what
  // softpipe_3d_reads says.
  template <class Record>
  typename Filter::Value trilinear(const TapSet& t, Record& rec) const {
    const auto taps = softpipe_3d_taps(t.x.i0, t.x.i1, t.y.i0, t.y.i1, t.z.i0, t.z.i1);
    if (!stale_tiles_) {
      rec.reads(taps);
      return Filter::lerp(t.z.w, bilinear<1>(t.x, t.y, t.z.i0, 0), bilinear<1>(t.x, t.y, t.z.i1, 0));
    }
    const auto reads = softpipe_3d_reads(taps);
    rec.reads(reads);
    typename Filter::Value k[8];
    for (size_t i = 0; i < 8; ++i) k[i] = Filter::texel(at<1>(reads[i].x, reads[i].y, reads[i].z, 0));
    const auto r0 = Filter::lerp(t.x.w, k[0], k[1]), r1 = Filter::lerp(t.x.w, k[2], k[3]);
    const auto r2 = Filter::lerp(t.x.w, k[4], k[5]), r3 = Filter::lerp(t.x.w, k[6], k[7]);
    return Filter::lerp(t.z.w, Filter::lerp(t.y.w, r0, r1), Filter::lerp(t.y.w, r2, r3));
  }

  const uint8_t* texels_;
  CccFormula ccc_;
  bool fixed_layers_, stale_tiles_;
  int32_t tx_, ty_, tz_;
  float xs_, ys_, zs_, sx_, sy_;
};

using SampleFetch = ShaderSampler<Fixed8Filter>;
using FloatSampleFetch = ShaderSampler<Float32Filter>;
using SampleTaps = Fixed8Filter::TapSet;

}  // namespace pvtc::reference
