// The reference renderer (reference/renderer.h), under the driver model of the test context, against the GL
// slice renderer on that driver (llvmpipe; softpipe in the second run): whole frames,
// zero differing bytes, over formats, CCC formulas, layer interpolations, views (axis-aligned and
// oblique), slice counts, viewport sizes and volume sizes that are not multiples of 4.
#include <random>

#include <catch2/catch.hpp>

#include "codec/block_decode.h"
#include "codec/group_codec.h"
#include "gpu/frame_bytes_test.h"
#include "gpu/gl_test_context.h"
#include "gpu/slice_renderer.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"
#include "tests/support/noisy_blob.h"

using namespace pvtc;
using namespace pvtc::reference;
using pvtc::gpu::test::differing_bytes;
using pvtc::gpu::test::visible_pixels;

namespace {

std::vector<uint8_t> test_volume(Extent3 e, uint32_t seed) {
  return test::noisy_blob(e, seed, {0.45, 0.55, 0.5, 1.6, 50});
}

struct View {
  std::array<double, 3> rotation;
  double scale;
  uint32_t width, height, slices;
};

}  // namespace

TEST_CASE("reference frames equal GL frames byte for byte under the driver's model",
          "[gl][render][reference][softpipe]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  RenderOptions ro;
  ro.model = gpu::test::context_model();
  const View views[] = {
      {{0, 0, 0}, 1.0, 32, 24, 0},         // axis-aligned, default slice count
      {{20, 35, 10}, 1.2, 37, 29, 23},     // oblique
      {{-61, 117, 205}, 1.6, 26, 34, 64},  // oblique, many slices, zoomed in
  };
  const Extent3 extents[] = {{13, 10, 7}, {9, 14, 5}};
  size_t renders = 0;
  for (const Extent3 e : extents) {
    const std::vector<std::vector<uint8_t>> steps = {test_volume(e, 11), test_volume(e, 12), test_volume(e, 13)};
    const std::vector<std::span<const uint8_t>> spans(steps.begin(), steps.end());
    for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
      for (CccFormula ccc : {CccFormula::Exact, CccFormula::Thesis}) {
        if (f != Format::EPVTC && ccc == CccFormula::Thesis) continue;
        std::vector<uint8_t> payload;
        if (f == Format::Raw) {
          payload = steps[0];
        } else {
          EncodeOptions opt;
          opt.format = f;
          opt.quality = Quality::Fast;
          opt.profile = DecodeProfile::Llvmpipe;
          opt.ccc = ccc;
          payload = encode_group(opt, e, spans);
        }
        gpu::GroupTexture tex(ctx, f, e);
        tex.upload(payload);
        const std::vector<Rgba8> texels =
            f == Format::Raw ? std::vector<Rgba8>{} : decode_group_texels(f, e, payload, ro.model.decode);
        for (LayerInterpolation layers : {LayerInterpolation::Fixed8, LayerInterpolation::Float}) {
          if (f == Format::Raw && layers == LayerInterpolation::Float) continue;
          for (size_t vi = 0; vi < std::size(views); ++vi) {
            const View& view = views[vi];
            const uint32_t channel = f == Format::Raw ? 0 : uint32_t(vi % 3);
            SceneParams p;
            p.rotation_deg = view.rotation;
            p.scale = view.scale;
            p.width = view.width;
            p.height = view.height;
            p.slices = view.slices;
            p.layers = layers;
            p.ccc = ccc;
            const Scene s = make_scene(e, {1, 1.25, 1.5}, transfer_preset(vi == 1 ? "fire" : "vorticity"), p);
            const FrameVolume vol =
                f == Format::Raw ? frame_volume_raw(e, payload) : frame_volume_texels(f, e, texels, channel);
            gpu::SliceRenderer renderer(ctx, s);
            const auto gl = renderer.render(tex, channel);
            const auto ref = render_frame(s, vol, ro);
            INFO(to_string(f) << " channel " << channel << ": " << s.to_string());
            CHECK(visible_pixels(gl) > 50);
            CHECK(differing_bytes(gl, ref) == 0);
            ++renders;
          }
        }
      }
  }
  CHECK(renders == 2 * 3 * (1 + 2 + 4));
}
