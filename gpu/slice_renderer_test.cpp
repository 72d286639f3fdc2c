// The GL slice renderer against the stage models of reference/, pixel for pixel on llvmpipe: each pixel is
// recomputed here from slice_geometry, the filter models, the transfer lookup and the blend.
#include "gpu/slice_renderer.h"
#include "tests/support/noisy_blob.h"

#include <random>

#include <catch2/catch.hpp>

#include "codec/block_decode.h"
#include "codec/group_codec.h"
#include "gpu/gl_test_context.h"
#include "reference/blend.h"
#include "reference/fixed8_filter.h"
#include "reference/output_conversion.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

std::vector<uint8_t> test_volume(Extent3 e, uint32_t seed) {
  return test::noisy_blob(e, seed, {0.5, 0.5, 0.5, 1.6, 40});
}

Scene test_scene(Extent3 e) {
  SceneParams p;
  p.rotation_deg = {20, 35, 10};
  p.width = 40;
  p.height = 32;
  return make_scene(e, {1, 1, 1.5}, transfer_preset("fire"), p);
}

// The value fed to the transfer function at volume coordinate v, as the shader computes it.
using ValueAt = std::function<float(const Vec3f& v)>;

std::vector<uint8_t> reference_image(const Scene& s, const ValueAt& value_at) {
  const SliceGeometry g = slice_geometry(s);
  std::vector<uint8_t> img(size_t(s.width) * s.height * 4, 0);
  for (uint32_t py = 0; py < s.height; ++py)
    for (uint32_t px = 0; px < s.width; ++px) {
      Texel dst{0, 0, 0, 0};
      for (const auto& slice : g.slices) {
        const Vec3f v = volume_coordinate(slice, g.du, g.dv, px, py);
        if (!inside_volume(v)) continue;
        dst = blend_premultiplied_over(transfer_lookup(s.transfer, value_at(v)), dst);
      }
      std::copy(dst.begin(), dst.end(), img.begin() + (size_t(py) * s.width + px) * 4);
    }
  return img;
}

size_t differing_pixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); i += 4) n += !std::equal(a.begin() + i, a.begin() + i + 4, b.begin() + i);
  return n;
}

size_t visible_pixels(const std::vector<uint8_t>& a) {
  size_t n = 0;
  for (size_t i = 3; i < a.size(); i += 4) n += a[i] != 0;
  return n;
}

}  // namespace

TEST_CASE("GL raw-volume rendering equals the reference stages pixel for pixel", "[gl][render]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{12, 10, 7};
  const auto voxels = test_volume(e, 1);
  const Scene s = test_scene(e);
  gpu::GroupTexture tex(ctx, Format::Raw, e);
  tex.upload(voxels);
  gpu::SliceRenderer renderer(ctx, s);
  const auto gl = renderer.render(tex, 0);
  const TextureView view{voxels.data(), 1, e.x, e.y, e.z};
  const auto ref = reference_image(s, [&](const Vec3f& v) {
    return unorm8_to_float(sample_trilinear(view, v[0], v[1], v[2], Wrap::ClampToEdge)[0]);
  });
  CHECK(visible_pixels(ref) > 100);
  CHECK(differing_pixels(gl, ref) == 0);
}

TEST_CASE("GL PVTC and E-PVTC rendering equals the reference stages pixel for pixel", "[gl][render]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{10, 9, 6};  // x and y padded to 12
  std::vector<std::vector<uint8_t>> steps = {test_volume(e, 2), test_volume(e, 3), test_volume(e, 4)};
  std::vector<std::span<const uint8_t>> spans(steps.begin(), steps.end());
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    for (CccFormula ccc : {CccFormula::Exact, CccFormula::Thesis}) {
      if (f == Format::PVTC && ccc == CccFormula::Thesis) continue;
      EncodeOptions opt;
      opt.format = f;
      opt.quality = Quality::Fast;
      opt.profile = DecodeProfile::Llvmpipe;
      opt.ccc = ccc;
      const auto payload = encode_group(opt, e, spans);
      Scene s = test_scene(e);
      s.ccc = ccc;
      gpu::GroupTexture tex(ctx, f, e);
      tex.upload(payload);
      gpu::SliceRenderer renderer(ctx, s);
      const auto texels = decode_group_texels(f, e, payload, DecodeProfile::Llvmpipe);
      const Extent3 p = tex.padded();
      const TextureView view{&texels.data()->r, 4, p.x, p.y, p.z};
      const float sx = float(double(e.x) / p.x), sy = float(double(e.y) / p.y);
      const float scale = ccc == CccFormula::Exact ? float(15.0 / 255.0) : 1.0f / 16.0f;
      for (uint32_t channel = 0; channel < 3; ++channel) {
        INFO(to_string(f) << " " << to_string(ccc) << " channel " << channel);
        const auto gl = renderer.render(tex, channel);
        const auto ref = reference_image(s, [&](const Vec3f& v) {
          const float st0 = v[0] * sx, st1 = v[1] * sy;
          const AxisTaps z = linear_taps(v[2], e.z, Wrap::ClampToEdge);
          const Texel a = sample_bilinear(view, st0, st1, uint32_t(z.i0), Wrap::ClampToEdge);
          const Texel b = sample_bilinear(view, st0, st1, uint32_t(z.i1), Wrap::ClampToEdge);
          const int c = lerp_fixed(z.w, a[channel], b[channel]);
          if (f == Format::PVTC) return float(c) * (1.0f / 255.0f);
          const int k = lerp_fixed(z.w, a[3], b[3]);
          const float corr = float(k) * scale;
          const float sum = float(c) + corr;
          const float shifted = sum - 7.0f;
          return shifted * (1.0f / 255.0f);
        });
        CHECK(visible_pixels(ref) > 100);
        CHECK(differing_pixels(gl, ref) == 0);
      }
    }
  }
}
