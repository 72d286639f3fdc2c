// Scenes whose images are known without the stage models: an empty volume, a constant volume and a single
// bright slab, through the GL slice renderer for raw, PVTC and E-PVTC groups. The expectations come from the
// geometry of an orthographic view (SPEC §6: the bounding sphere fills the shorter side) and from the
// compositing formula, so a renderer that misplaces the volume, drops slices or mis-decodes a constant block
// fails here even if it agreed with a wrong reference.
#include <cmath>

#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "gpu/gl_test_context.h"
#include "gpu/slice_renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

constexpr uint32_t kSize = 64;  // viewport, square
constexpr Extent3 kVolume{16, 16, 16};

// Value 0 is fully transparent black; value 255 is white with opacity 0.3 per voxel spacing.
TransferFunction white_tf() {
  return parse_transfer_function(
      R"({"name": "white", "points": [{"value": 0, "color": [0, 0, 0], "alpha": 0},
                                      {"value": 255, "color": [1, 1, 1], "alpha": 0.3}]})",
      "simple_scenes_test");
}

struct Frame {
  std::vector<uint8_t> rgba;
  double pixel = 0;  // world units per pixel
  uint8_t alpha(uint32_t px, uint32_t py) const { return rgba[(size_t(py) * kSize + px) * 4 + 3]; }
  // Eye-space offset of a pixel centre from the image centre, in world units (the sign does not matter:
  // every scene here is symmetric about the centre).
  double eye(uint32_t p) const { return (p + 0.5 - kSize / 2.0) * pixel; }
};

// Renders `steps` (three equal steps for PVTC/E-PVTC) of a 16³ volume, step 0, with rotation `rot`.
Frame render(Format f, const std::vector<uint8_t>& voxels, std::array<double, 3> rot) {
  gpu::GlContext& ctx = gpu::test::gl_context();
  SceneParams p;
  p.rotation_deg = rot;
  p.width = p.height = kSize;
  const Scene s = make_scene(kVolume, {1, 1, 1}, white_tf(), p);
  std::vector<std::span<const uint8_t>> steps(format_info(f).steps_per_group, voxels);
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  gpu::GroupTexture tex(ctx, f, kVolume);
  tex.upload(encode_group(opt, kVolume, steps));
  gpu::SliceRenderer r(ctx, s);
  Frame fr;
  fr.rgba = r.render(tex, 0);
  fr.pixel = 2 * r.geometry().radius / kSize;
  return fr;
}

const Format kFormats3[] = {Format::Raw, Format::PVTC, Format::EPVTC};

}  // namespace

TEST_CASE("an empty volume renders fully transparent", "[gl][render]") {
  for (Format f : kFormats3) {
    const Frame fr = render(f, std::vector<uint8_t>(kVolume.voxels(), 0), {20, 30, 0});
    CHECK(std::all_of(fr.rgba.begin(), fr.rgba.end(), [](uint8_t v) { return v == 0; }));
  }
}

TEST_CASE("a constant volume renders a uniform square with the composited opacity of its slices", "[gl][render]") {
  for (Format f : kFormats3) {
    INFO(to_string(f));
    const Frame fr = render(f, std::vector<uint8_t>(kVolume.voxels(), 255), {0, 0, 0});
    const double half = kVolume.x / 2.0;
    uint8_t inside = 0;
    size_t outside_lit = 0, inside_uneven = 0;
    for (uint32_t py = 0; py < kSize; ++py)
      for (uint32_t px = 0; px < kSize; ++px) {
        const double ax = std::abs(fr.eye(px)), ay = std::abs(fr.eye(py));
        if (ax > half + fr.pixel || ay > half + fr.pixel) outside_lit += fr.alpha(px, py) != 0;
        if (ax < half - fr.pixel && ay < half - fr.pixel) {
          if (!inside) inside = fr.alpha(px, py);
          inside_uneven += fr.alpha(px, py) != inside;
        }
      }
    CHECK(outside_lit == 0);
    CHECK(inside_uneven == 0);
    // Slices at depths -ρ + (k + ½)·2ρ/N cross the box where |depth| ≤ 8; each adds the corrected opacity a.
    SceneParams p;
    p.width = p.height = kSize;
    const Scene s = make_scene(kVolume, {1, 1, 1}, white_tf(), p);
    const double rho = fr.pixel * kSize / 2;
    int n = 0;
    for (uint32_t k = 0; k < s.slices; ++k) n += std::abs(-rho + (k + 0.5) * 2 * rho / s.slices) <= half;
    const double a = s.transfer[255][3] / 255.0;
    const double expected = 255 * (1 - std::pow(1 - a, n));
    CHECK(std::abs(inside - expected) <= 0.02 * 255);  // 8-bit rounding per slice accumulates
    // And that opacity is what 16 voxel spacings of opacity 0.3 give: the opacity correction works.
    CHECK(std::abs(inside - 255 * (1 - std::pow(0.7, 16))) <= 0.02 * 255);
  }
}

TEST_CASE("a single bright slab, seen edge-on, renders as a band of the slab's width", "[gl][render]") {
  // z = 6..9 bright (world z from -2 to +2 about the centre; trilinear reaches ±2.5): turned 90° about Y,
  // the slab's normal lies across the image, so the band is |x_eye| < 2.5 wide and 16 tall.
  std::vector<uint8_t> v(kVolume.voxels(), 0);
  for (uint32_t z = 6; z <= 9; ++z)
    for (uint32_t y = 0; y < kVolume.y; ++y)
      for (uint32_t x = 0; x < kVolume.x; ++x) v[kVolume.index(x, y, z)] = 255;
  for (Format f : kFormats3) {
    INFO(to_string(f));
    const Frame fr = render(f, v, {0, 90, 0});
    size_t band_dark = 0, off_band_lit = 0;
    for (uint32_t py = 0; py < kSize; ++py)
      for (uint32_t px = 0; px < kSize; ++px) {
        const double ax = std::abs(fr.eye(px)), ay = std::abs(fr.eye(py));
        if ((ax > 2.5 + fr.pixel || ay > 8 + fr.pixel)) off_band_lit += fr.alpha(px, py) != 0;
        if (ax < 1.5 && ay < 8 - fr.pixel) band_dark += fr.alpha(px, py) == 0;
      }
    CHECK(off_band_lit == 0);
    CHECK(band_dark == 0);
  }
}
