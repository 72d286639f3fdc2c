#include "reference/scene.h"

#include <catch2/catch.hpp>

#include "reference/renderer.h"
#include "tests/support/noisy_blob.h"
#include "util/error.h"

using namespace pvtc::reference;

TEST_CASE("default slice count: the diagonal in voxels, rounded up", "[scene]") {
  CHECK(default_slice_count({3, 4, 12}) == 13);        // exactly 13
  CHECK(default_slice_count({128, 128, 128}) == 222);  // 221.70
  CHECK(default_slice_count({1, 1, 1}) == 2);          // 1.73
  CHECK(slice_spacing_ratio({3, 4, 12}, {1, 1, 1}, 13) == Approx(1.0));
  CHECK(slice_spacing_ratio({3, 4, 12}, {2, 2, 2}, 13) == Approx(1.0));  // Δs₀ scales with the spacing
  CHECK(slice_spacing_ratio({3, 4, 12}, {1, 1, 1}, 26) == Approx(0.5));
}

TEST_CASE("make_scene resolves slices and prepares the table", "[scene]") {
  const TransferFunction tf = transfer_preset("fire");
  SceneParams p;
  p.width = 64;
  p.height = 32;
  const Scene s = make_scene({3, 4, 12}, {1, 1, 1}, tf, p);
  CHECK(s.slices == 13);
  CHECK(s.transfer == premultiply(tabulate(tf)));  // ratio 1: no correction
  CHECK(s.framebuffer == FramebufferFormat::RGBA8);
  CHECK(s.layers == LayerInterpolation::Fixed8);
  CHECK(s.to_string().find("13 slices") != std::string::npos);
  p.slices = 26;
  CHECK(make_scene({3, 4, 12}, {1, 1, 1}, tf, p).transfer == premultiply(opacity_correct(tabulate(tf), 0.5)));
}

TEST_CASE("make_scene rejects bad parameters", "[scene]") {
  const TransferFunction tf = transfer_preset("ct");
  SceneParams p;
  CHECK_THROWS_AS(make_scene({0, 4, 4}, {1, 1, 1}, tf, p), pvtc::UsageError);
  CHECK_THROWS_AS(make_scene({4, 4, 4}, {1, 0, 1}, tf, p), pvtc::UsageError);
  p.width = 0;
  CHECK_THROWS_AS(make_scene({4, 4, 4}, {1, 1, 1}, tf, p), pvtc::UsageError);
  p.width = 8;
  p.scale = -1;
  CHECK_THROWS_AS(make_scene({4, 4, 4}, {1, 1, 1}, tf, p), pvtc::UsageError);
}

TEST_CASE("names of the scene enums round-trip", "[scene]") {
  for (auto f : {FramebufferFormat::RGBA8, FramebufferFormat::RGBA16F, FramebufferFormat::RGBA32F})
    CHECK(parse_framebuffer_format(to_string(f)) == f);
  for (auto l : {LayerInterpolation::Fixed8, LayerInterpolation::Float})
    CHECK(parse_layer_interpolation(to_string(l)) == l);
  CHECK(!parse_framebuffer_format("rgb565"));
}

TEST_CASE("a region draws part of the viewport: the whole one is the frame, a part its pixels", "[scene]") {
  const pvtc::Extent3 e{21, 18, 13};
  const auto voxels = pvtc::test::noisy_blob(e, 3, {0.5, 0.5, 0.5, 1.6, 40});
  const FrameVolume vol = frame_volume_raw(e, voxels);
  SceneParams p;
  p.rotation_deg = {20, 35, 10};
  p.width = 48;
  p.height = 40;
  const Scene full = make_scene(e, {1, 1, 1}, transfer_preset("ct"), p);
  const std::vector<uint8_t> frame = render_frame(full, vol);
  p.region = {0, 0, 48, 40};  // the whole viewport: the same scene, the same bytes
  CHECK(render_frame(make_scene(e, {1, 1, 1}, transfer_preset("ct"), p), vol) == frame);
  // A part: the same rays, so the same pixels but for the fp32 rounding of the slices' bases.
  p.region = {17, 11, 9, 7};
  const Scene part = make_scene(e, {1, 1, 1}, transfer_preset("ct"), p);
  CHECK(part.width == 9);
  CHECK(part.height == 7);
  CHECK(part.view_width == 48);
  CHECK(part.to_string().find("region 9x7 at 17,11") != std::string::npos);
  const std::vector<uint8_t> img = render_frame(part, vol);
  size_t same = 0, lit = 0;
  int worst = 0;
  for (uint32_t y = 0; y < 7; ++y)
    for (uint32_t x = 0; x < 9; ++x) {
      bool equal = true;
      for (int c = 0; c < 4; ++c) {
        const int a = img[(size_t(y) * 9 + x) * 4 + c], b = frame[(size_t(y + 11) * 48 + x + 17) * 4 + c];
        worst = std::max(worst, std::abs(a - b));
        equal = equal && a == b;
        lit += c == 3 && a > 0;
      }
      same += equal;
    }
  CHECK(lit > 30);                // the region sees the volume
  CHECK(same >= 9 * 7 * 9 / 10);  // most pixels identical
  CHECK(worst <= 8);
  p.region = {40, 0, 9, 7};  // past the right edge
  CHECK_THROWS_AS(make_scene(e, {1, 1, 1}, transfer_preset("ct"), p), pvtc::UsageError);
  p.region = {0, 0, 9, 0};
  CHECK_THROWS_AS(make_scene(e, {1, 1, 1}, transfer_preset("ct"), p), pvtc::UsageError);
}
