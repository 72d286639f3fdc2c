// The per-sample arithmetic of the GL shader, one copy for render_frame() and trace_pixel(): a volume
// coordinate's texture taps (SampleFetch::taps) and the value the transfer function is looked up at
// (SampleFetch::value). Raw: hardware trilinear on the R8 3D texture. PVTC / E-PVTC: st = v.xy ·
// fp32(true/padded), bilinear per layer (x, then y), then the layer interpolation (fixed8: lerp8 of the two
// 8-bit results; float: a + fp32(w/256)·(b − a) on k·fp32(1/255)) and, for E-PVTC, the CCC correction after
// filtering. The format is a template parameter so the renderer's inner loop has no branch on it.
#pragma once

#include <array>
#include <cstdint>

#include "codec/ccc.h"
#include "codec/format.h"
#include "reference/fast_taps.h"
#include "reference/float_sampler.h"
#include "reference/output_conversion.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

struct SampleTaps {
  Taps x, y, z;  // z: the layer (PVTC / E-PVTC) or the 3D texture's z (raw)
};

class SampleFetch {
 public:
  SampleFetch(const Scene& scene, const FrameVolume& vol) : SampleFetch(scene, vol.view()) {}
  SampleFetch(const Scene& scene, const FrameTexels& vol)
      : texels_(vol.data), ccc_(scene.ccc), fixed_layers_(scene.layers == LayerInterpolation::Fixed8) {
    tx_ = int32_t(vol.texture.x);
    ty_ = int32_t(vol.texture.y);
    tz_ = int32_t(vol.texture.z);
    xs_ = float(vol.texture.x) * 256.0f;
    ys_ = float(vol.texture.y) * 256.0f;
    zs_ = float(vol.texture.z) * 256.0f;
    sx_ = float(double(vol.extent.x) / vol.texture.x);
    sy_ = float(double(vol.extent.y) / vol.texture.y);
  }

  // Texture coordinate × size per unit of v along each axis, in double: v → taps' t·size (for brick jumps).
  std::array<double, 3> texel_scale(Format f) const {
    const bool raw = f == Format::Raw;
    return {double(tx_) * (raw ? 1.0 : double(sx_)), double(ty_) * (raw ? 1.0 : double(sy_)), double(tz_)};
  }

  template <Format F>
  SampleTaps taps(const Vec3f& v) const {
    SampleTaps t;
    if constexpr (F == Format::Raw) {
      t.x = clamp_taps(v[0], xs_, tx_);
      t.y = clamp_taps(v[1], ys_, ty_);
    } else {
      const float st0 = v[0] * sx_, st1 = v[1] * sy_;
      t.x = clamp_taps(st0, xs_, tx_);
      t.y = clamp_taps(st1, ys_, ty_);
    }
    t.z = clamp_taps(v[2], zs_, tz_);
    return t;
  }

  template <Format F>
  float value(const SampleTaps& t) const {
    constexpr uint32_t C = F == Format::EPVTC ? 2 : 1;  // FrameVolume::channels
    const uint8_t a = bilinear<C>(t.x, t.y, t.z.i0, 0), b = bilinear<C>(t.x, t.y, t.z.i1, 0);
    if constexpr (F == Format::Raw) {
      return unorm8_to_float(lerp8(t.z.w, a, b));
    } else if constexpr (F == Format::PVTC) {
      if (fixed_layers_) return float(lerp8(t.z.w, a, b)) * (1.0f / 255.0f);
      const float wf = float(t.z.w) * (1.0f / 256.0f);
      const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
      const float d = fb - fa;
      const float m = wf * d;
      return fa + m;
    } else {
      const uint8_t ka = bilinear<C>(t.x, t.y, t.z.i0, 1), kb = bilinear<C>(t.x, t.y, t.z.i1, 1);
      if (fixed_layers_) {
        return ccc_correct_fixed8(ccc_, lerp8(t.z.w, a, b), lerp8(t.z.w, ka, kb));
      }
      const float wf = float(t.z.w) * (1.0f / 256.0f);
      const float fa = unorm8_to_float(a), fb = unorm8_to_float(b);
      const float ga = unorm8_to_float(ka), gb = unorm8_to_float(kb);
      const float d = fb - fa, e = gb - ga;
      const float m = wf * d, n = wf * e;
      const float c = fa + m, k = ga + n;
      return ccc_correct_float(ccc_, c, k);
    }
  }

  // The coordinate the shader hands the texture unit: raw v; PVTC / E-PVTC (st.x, st.y, zs = v.z·Z·256).
  std::array<float, 3> texture_coordinate(Format f, const Vec3f& v) const {
    if (f == Format::Raw) return {v[0], v[1], v[2]};
    return {v[0] * sx_, v[1] * sy_, v[2] * zs_};
  }

  // PVTC / E-PVTC: the 8-bit bilinear results of layers i0 and i1 for the channel, then for alpha (255 for
  // PVTC, whose DXT1 texels are opaque), and their layer interpolation lerp8 (the fixed8 path's c).
  struct LayerValues {
    uint8_t a = 0, b = 0, alpha_a = 255, alpha_b = 255, interpolated = 0;
  };
  LayerValues layer_values(Format f, const SampleTaps& t) const {
    LayerValues l;
    if (f == Format::EPVTC) {
      l.a = bilinear<2>(t.x, t.y, t.z.i0, 0), l.b = bilinear<2>(t.x, t.y, t.z.i1, 0);
      l.alpha_a = bilinear<2>(t.x, t.y, t.z.i0, 1), l.alpha_b = bilinear<2>(t.x, t.y, t.z.i1, 1);
    } else {
      l.a = bilinear<1>(t.x, t.y, t.z.i0, 0), l.b = bilinear<1>(t.x, t.y, t.z.i1, 0);
    }
    l.interpolated = lerp8(t.z.w, l.a, l.b);
    return l;
  }

  // The same with the format chosen at run time (trace_pixel).
  SampleTaps taps(Format f, const Vec3f& v) const {
    return f == Format::Raw ? taps<Format::Raw>(v) : taps<Format::PVTC>(v);  // PVTC and E-PVTC share taps
  }
  float value(Format f, const SampleTaps& t) const {
    switch (f) {
      case Format::Raw:
        return value<Format::Raw>(t);
      case Format::PVTC:
        return value<Format::PVTC>(t);
      case Format::EPVTC:
        return value<Format::EPVTC>(t);
    }
    return 0;
  }

 private:
  template <uint32_t C>
  const uint8_t* at(int32_t i, int32_t j, int32_t k) const {
    return texels_ + ((size_t(k) * uint32_t(ty_) + uint32_t(j)) * uint32_t(tx_) + uint32_t(i)) * C;
  }
  // Bilinear in layer k, channel ch, x then y (fixed_point_filter.cpp sample_bilinear).
  template <uint32_t C>
  uint8_t bilinear(const Taps& x, const Taps& y, int32_t k, uint32_t ch) const {
    const uint8_t r0 = lerp8(x.w, at<C>(x.i0, y.i0, k)[ch], at<C>(x.i1, y.i0, k)[ch]);
    const uint8_t r1 = lerp8(x.w, at<C>(x.i0, y.i1, k)[ch], at<C>(x.i1, y.i1, k)[ch]);
    return lerp8(y.w, r0, r1);
  }

  const uint8_t* texels_;
  CccFormula ccc_;
  bool fixed_layers_;
  int32_t tx_, ty_, tz_;
  float xs_, ys_, zs_, sx_, sy_;
};

// The same shader under the float32 filter model (driver model softpipe, FilterModel::Float32): the taps and
// weights of float_sampler.h for the hardware filters; the shader's own arithmetic (coordinates, the 8-bit
// layer weights, to8 = RNE(fp32(x · 255)), the CCC) unchanged, since it is the same GLSL.
struct FloatSampleTaps {
  FloatTaps x, y;  // hardware bilinear
  FloatTaps z;     // raw: hardware trilinear along z
  Taps layer;      // PVTC / E-PVTC: the shader's 8-bit layer interpolation
};

class FloatSampleFetch {
 public:
  FloatSampleFetch(const Scene& scene, const FrameVolume& vol) : FloatSampleFetch(scene, vol.view()) {}
  FloatSampleFetch(const Scene& scene, const FrameTexels& vol)
      : texels_(vol.data), ccc_(scene.ccc), fixed_layers_(scene.layers == LayerInterpolation::Fixed8) {
    tx_ = int32_t(vol.texture.x);
    ty_ = int32_t(vol.texture.y);
    tz_ = int32_t(vol.texture.z);
    zs_ = float(vol.texture.z) * 256.0f;
    sx_ = float(double(vol.extent.x) / vol.texture.x);
    sy_ = float(double(vol.extent.y) / vol.texture.y);
  }

  template <Format F>
  FloatSampleTaps taps(const Vec3f& v) const {
    FloatSampleTaps t;
    if constexpr (F == Format::Raw) {
      t.x = float_taps_clamp(v[0], tx_);
      t.y = float_taps_clamp(v[1], ty_);
      t.z = float_taps_clamp(v[2], tz_);
    } else {
      const float st0 = v[0] * sx_, st1 = v[1] * sy_;
      t.x = float_taps_clamp(st0, tx_);
      t.y = float_taps_clamp(st1, ty_);
      t.layer = clamp_taps(v[2], zs_, tz_);
    }
    return t;
  }

  template <Format F>
  float value(const FloatSampleTaps& t) const {
    constexpr uint32_t C = F == Format::EPVTC ? 2 : 1;
    if constexpr (F == Format::Raw) {
      return lerp_f32(t.z.w, bilinear<C>(t.x, t.y, t.z.i0, 0), bilinear<C>(t.x, t.y, t.z.i1, 0));
    } else {
      const float a = bilinear<C>(t.x, t.y, t.layer.i0, 0), b = bilinear<C>(t.x, t.y, t.layer.i1, 0);
      const uint32_t w = t.layer.w;
      if (fixed_layers_) {
        const int c = lerp8(w, to8(a), to8(b));
        if constexpr (F == Format::PVTC) {
          return float(c) * (1.0f / 255.0f);
        } else {
          const float ka = bilinear<C>(t.x, t.y, t.layer.i0, 1), kb = bilinear<C>(t.x, t.y, t.layer.i1, 1);
          return ccc_correct_fixed8(ccc_, c, lerp8(w, to8(ka), to8(kb)));
        }
      }
      const float wf = float(w) * (1.0f / 256.0f);
      const float c = lerp_f32(wf, a, b);
      if constexpr (F == Format::PVTC) {
        return c;
      } else {
        const float ka = bilinear<C>(t.x, t.y, t.layer.i0, 1), kb = bilinear<C>(t.x, t.y, t.layer.i1, 1);
        return ccc_correct_float(ccc_, c, lerp_f32(wf, ka, kb));
      }
    }
  }

  // The value at volume coordinate v with the format chosen at run time (the conformance readout check).
  float value(Format f, const Vec3f& v) const {
    switch (f) {
      case Format::Raw:
        return value<Format::Raw>(taps<Format::Raw>(v));
      case Format::PVTC:
        return value<Format::PVTC>(taps<Format::PVTC>(v));
      case Format::EPVTC:
        return value<Format::EPVTC>(taps<Format::EPVTC>(v));
    }
    return 0;
  }

 private:
  // The shader's to8(x) = int(round(x · 255.0)); GLSL round() is roundEven in Mesa.
  static int to8(float x) { return round_even(x * 255.0f); }

  template <uint32_t C>
  float texel(int32_t i, int32_t j, int32_t k, uint32_t ch) const {
    return unorm8_to_float(texels_[((size_t(k) * uint32_t(ty_) + uint32_t(j)) * uint32_t(tx_) + uint32_t(i)) * C + ch]);
  }
  template <uint32_t C>
  float bilinear(const FloatTaps& x, const FloatTaps& y, int32_t k, uint32_t ch) const {
    const float r0 = lerp_f32(x.w, texel<C>(x.i0, y.i0, k, ch), texel<C>(x.i1, y.i0, k, ch));
    const float r1 = lerp_f32(x.w, texel<C>(x.i0, y.i1, k, ch), texel<C>(x.i1, y.i1, k, ch));
    return lerp_f32(y.w, r0, r1);
  }

  const uint8_t* texels_;
  CccFormula ccc_;
  bool fixed_layers_;
  int32_t tx_, ty_, tz_;
  float zs_, sx_, sy_;
};

}  // namespace pvtc::reference
