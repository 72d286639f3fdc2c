#include "reference/slice_geometry.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pvtc::reference;
using pvtc::Extent3;

namespace {
Scene scene_of(Extent3 e, std::array<double, 3> rot, uint32_t w, uint32_t h, uint32_t slices) {
  SceneParams p;
  p.rotation_deg = rot;
  p.width = w;
  p.height = h;
  p.slices = slices;
  return make_scene(e, {1, 1, 1}, transfer_preset("fire"), p);
}
}  // namespace

TEST_CASE("unrotated view: the centre pixel of the middle slice is the volume centre", "[geometry]") {
  // 64x64 viewport: pixel 32's left edge is the centre; with 3 slices the middle one is at depth 0.
  const Scene s = scene_of({8, 8, 8}, {0, 0, 0}, 64, 64, 3);
  const SliceGeometry g = slice_geometry(s);
  REQUIRE(g.slices.size() == 3);
  const Vec3f v = volume_coordinate(g.slices[1], g.du, g.dv, 32, 32);
  // fx = 32.5: half a pixel past the centre; one pixel is 2ρ/64 of the world, ρ = √192/2.
  const double pixel = 2 * g.radius / 64 / 8;  // in normalised volume units
  CHECK(v[0] == Approx(0.5 + 0.5 * pixel));
  CHECK(v[1] == Approx(0.5 + 0.5 * pixel));
  CHECK(v[2] == Approx(0.5));
  // The farthest slice is drawn first: depth −ρ + ρ/3 lies at the back, v.z < 0.5 (the viewer looks along −z).
  CHECK(volume_coordinate(g.slices[0], g.du, g.dv, 32, 32)[2] < 0.5f);
}

TEST_CASE("a 90 degree rotation about Y turns eye x into volume z", "[geometry]") {
  const Scene s = scene_of({4, 6, 10}, {0, 90, 0}, 32, 32, 5);
  const SliceGeometry g = slice_geometry(s);
  CHECK(g.du[0] == Approx(0).margin(1e-7));
  CHECK(g.du[1] == Approx(0).margin(1e-7));
  CHECK(std::abs(g.du[2]) > 0);
  CHECK(g.dv[1] > 0);
}

TEST_CASE("slices span the bounding sphere at the scene's spacing", "[geometry]") {
  const Scene s = scene_of({3, 4, 12}, {0, 0, 0}, 16, 8, 13);  // ρ = 6.5, 13 slices one unit apart
  const SliceGeometry g = slice_geometry(s);
  REQUIRE(g.slices.size() == 13);
  CHECK(g.radius == Approx(6.5));
  CHECK(g.half_width == Approx(13.0));  // wider than high: the shorter side (height) holds ρ
  CHECK(g.half_height == Approx(6.5));
  for (size_t k = 1; k < g.slices.size(); ++k)
    CHECK(g.slices[k].base[2] - g.slices[k - 1].base[2] == Approx(1.0 / 12).epsilon(1e-5));
}

TEST_CASE("volume_coordinate is the unfused fp32 sum in a fixed order", "[geometry]") {
  const SliceFrame f{{0.1f, 0.2f, 0.3f}};
  const Vec3f du{1e-3f, 3e-7f, -2e-3f}, dv{-7e-4f, 1e-3f, 5e-5f};
  const Vec3f v = volume_coordinate(f, du, dv, 17, 230);
  for (int a = 0; a < 3; ++a) {
    const float x = 17.5f * du[a], y = 230.5f * dv[a];
    const float sx = f.base[a] + x;
    CHECK(v[a] == sx + y);
  }
  CHECK(inside_volume({0, 1, 0.5f}));
  CHECK(!inside_volume({-1e-9f, 0.5f, 0.5f}));
  CHECK(!inside_volume({0.5f, 1.0000001f, 0.5f}));
}

TEST_CASE("coord_error bounds the fp32 coordinates' distance from the affine model", "[geometry]") {
  struct View {
    std::array<double, 3> rot, spacing;
    double scale;
  };
  const View views[] = {{{20, 30, 0}, {1, 1, 1}, 1.0},
                        {{-61, 117, 205}, {1, 1.25, 1.5}, 0.1},
                        {{0, 1e-3, 0}, {1, 1, 8}, 0.05},
                        {{45, 45, 45}, {3, 1, 1}, 4.0}};
  for (const View& view : views) {
    SceneParams p;
    p.rotation_deg = view.rot;
    p.scale = view.scale;
    p.width = 301;
    p.height = 203;
    p.slices = 157;
    const Scene s =
        make_scene({64, 50, 40}, {view.spacing[0], view.spacing[1], view.spacing[2]}, transfer_preset("fire"), p);
    const SliceGeometry g = slice_geometry(s);
    const std::array<double, 3> step = slice_step(g);
    double worst = 0;  // the largest error as a fraction of the bound
    for (uint32_t k = 0; k < g.slices.size(); k += 3)
      for (uint32_t py = 0; py < s.height; py += 7)
        for (uint32_t px = 0; px < s.width; px += 5) {
          const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
          for (int a = 0; a < 3; ++a) {
            const double affine = double(g.slices.front().base[a]) + k * step[a] + (px + 0.5) * double(g.du[a]) +
                                  (py + 0.5) * double(g.dv[a]);
            REQUIRE(std::abs(double(v[a]) - affine) <= g.coord_error[a]);
            worst = std::max(worst, std::abs(double(v[a]) - affine) / g.coord_error[a]);
          }
        }
    CHECK(worst > 0.01);  // the bound is not vacuous
  }
}

TEST_CASE("each coordinate is monotone along a pixel's slices, so the slices inside are consecutive", "[geometry]") {
  const std::array<double, 3> rotations[] = {{0, 0, 0},   {0, 1e-4, 0},    {90, 0, 1e-5},
                                             {31, 17, 5}, {-61, 117, 205}, {180, 90, 45}};
  uint64_t inside_runs = 0;
  for (const auto& rot : rotations) {
    const Scene s = scene_of({37, 29, 41}, rot, 48, 40, 97);
    const SliceGeometry g = slice_geometry(s);
    for (uint32_t py = 0; py < s.height; py += 3)
      for (uint32_t px = 0; px < s.width; px += 3) {
        int direction[3] = {0, 0, 0};
        int runs = 0;
        bool was_inside = false;
        Vec3f prev = volume_coordinate(g.slices[0], g.du, g.dv, px, py);
        for (uint32_t k = 0; k < g.slices.size(); ++k) {
          const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
          for (int a = 0; a < 3; ++a) {
            const int d = v[a] > prev[a] ? 1 : v[a] < prev[a] ? -1 : 0;
            INFO("rotation " << rot[0] << " " << rot[1] << " " << rot[2] << ", pixel " << px << " " << py << ", slice "
                             << k << ", axis " << a);
            REQUIRE(d * direction[a] >= 0);  // never turns back
            if (d != 0) direction[a] = d;
          }
          const bool in = inside_volume(v);
          runs += in && !was_inside;
          was_inside = in;
          prev = v;
        }
        REQUIRE(runs <= 1);
        inside_runs += runs;
      }
  }
  CHECK(inside_runs > 300);
}
