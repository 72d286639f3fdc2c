// ASTC frames: the reference renderer under the test context's driver model against the GL slice renderer on
// that driver (llvmpipe; softpipe in the second run), zero differing bytes, for every 2D footprint, three and
// four steps a group (the step in R, G, B or A), extents that are not multiples of the footprint; and the 3D
// footprints refused by the GL path with the extension named, drawn by the reference.
#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "gpu/frame_bytes_test.h"
#include "gpu/gl_test_context.h"
#include "gpu/slice_renderer.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"
#include "tests/support/noisy_blob.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::reference;
using pvtc::gpu::test::differing_bytes;
using pvtc::gpu::test::visible_pixels;

namespace {

std::vector<std::vector<uint8_t>> test_steps(Extent3 e, uint32_t n) {
  std::vector<std::vector<uint8_t>> out;
  for (uint32_t i = 0; i < n; ++i) out.push_back(test::noisy_blob(e, 21 + i, {0.45, 0.55, 0.5, 1.6, 50}));
  return out;
}

std::vector<uint8_t> encode(Format f, Extent3 e, const std::vector<std::vector<uint8_t>>& steps) {
  const std::vector<std::span<const uint8_t>> spans(steps.begin(), steps.end());
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  return encode_group(opt, e, spans);
}

Scene scene_for(Extent3 e, uint32_t i) {
  SceneParams p;
  p.rotation_deg = {20.0 + 7 * i, 35.0 - 5 * i, 10};
  p.width = 33;
  p.height = 27;
  return make_scene(e, {1, 1.25, 1.5}, transfer_preset(i % 2 ? "fire" : "vorticity"), p);
}

}  // namespace

TEST_CASE("ASTC reference frames equal GL frames byte for byte at every 2D footprint",
          "[gl][render][reference][astc][softpipe]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  RenderOptions ro;
  ro.model = gpu::test::context_model();
  const Extent3 e{23, 19, 5};  // a multiple of no footprint's width or height but 23x19's own
  uint32_t i = 0, renders = 0;
  for (const FormatInfo& fi : kFormats) {
    if (!is_astc(fi.format) || fi.block.z != 1) continue;
    const auto steps = test_steps(e, fi.steps_per_group);
    const std::vector<uint8_t> payload = encode(fi.format, e, steps);
    gpu::GroupTexture tex(ctx, fi.format, e);
    CHECK(tex.target() == GL_TEXTURE_2D_ARRAY);
    tex.upload(payload);
    CHECK(tex.read_back() == payload);
    const uint32_t channel = i % fi.steps_per_group;  // R, G, B and, for 4 steps, A in turn
    const Scene s = scene_for(e, i);
    gpu::SliceRenderer renderer(ctx, s);
    const auto gl = renderer.render(tex, channel);
    const auto ref =
        render_frame(s, frame_volume_group(fi.format, e, payload, channel, ro.model.decode_for(fi.format)), ro);
    const auto on_demand = render_frame(s, FrameGroup{fi.format, e, payload, channel}, ro);
    INFO(fi.name << " channel " << channel << ": " << s.to_string());
    CHECK(differing_bytes(gl, ref) == 0);
    CHECK(on_demand == ref);
    ++i, ++renders;
  }
  CHECK(renders == 28);
}

TEST_CASE("3D ASTC footprints: the GL path refuses them naming the extension, the reference draws them",
          "[gl][render][reference][astc]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{11, 9, 7};
  const Format f = *astc_format({4, 4, 4}, 4);
  try {
    gpu::GroupTexture tex(ctx, f, e);
    FAIL("a 3D ASTC texture was made");
  } catch (const UnsupportedError& err) {
    CHECK_THAT(err.what(), Catch::Matchers::Contains("GL_OES_texture_compression_astc"));
  }
  const auto steps = test_steps(e, 4);
  const std::vector<uint8_t> payload = encode(f, e, steps);
  RenderOptions ro;
  ro.model = gpu::test::context_model();
  const Scene s = scene_for(e, 0);
  const FrameVolume v = frame_volume_group(f, e, payload, 3, ro.model.decode_for(f));
  CHECK(v.texture == Extent3{12, 12, 7});  // padded in x and y; the padding layers are not sampled
  const auto img = render_frame(s, v, ro);
  CHECK(visible_pixels(img) > 50);
  CHECK(render_frame(s, FrameGroup{f, e, payload, 3}, ro) == img);
}
