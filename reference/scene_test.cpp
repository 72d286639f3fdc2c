#include "reference/scene.h"

#include <catch2/catch.hpp>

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
