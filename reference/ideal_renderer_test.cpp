// The ideal renderer against closed forms and against the 8-bit reference renderer on 8-bit data.
#include "reference/ideal_renderer.h"

#include <catch2/catch.hpp>

#include "reference/renderer.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

TransferFunction constant_tf(double alpha) {
  TransferFunction tf;
  tf.points = {{0, 0.2, 0.6, 1.0, alpha}, {255, 0.2, 0.6, 1.0, alpha}};
  return tf;
}

}  // namespace

TEST_CASE("evaluate_transfer matches the tabulated table at integer values", "[reference][ideal]") {
  const TransferFunction tf = transfer_preset("fire");
  const TransferTable t = tabulate(tf);
  for (int v = 0; v < 256; ++v) {
    const auto c = evaluate_transfer(tf, v);
    for (int i = 0; i < 4; ++i) CHECK(std::lround(std::clamp(c[i], 0.0, 1.0) * 255) == t[v][i]);
  }
}

TEST_CASE("ideal opacity through a homogeneous box follows 1 − (1 − α)^(L/Δs₀)", "[reference][ideal]") {
  // Axis-aligned view of a 16³ cube: every ray through the middle crosses 16 voxel spacings.
  const Extent3 e{16, 16, 16};
  const std::vector<float> voxels(e.voxels(), 100.0f);
  const TransferFunction tf = constant_tf(0.05);
  SceneParams p;
  p.width = p.height = 32;
  p.slices = 200;
  const Scene s = make_scene(e, {}, tf, p);
  const double expected = 1 - std::pow(0.95, 16.0);
  const size_t centre = (size_t(16) * 32 + 16) * 4;
  const ValueRange range{0, 255};
  const auto march = render_ideal(s, tf, voxels, range, {IdealIntegration::RayMarch, 0.1});
  CHECK(march[centre + 3] == Approx(expected).epsilon(1e-9));
  CHECK(march[centre + 2] == Approx(expected * 1.0).epsilon(1e-9));  // premultiplied blue
  // Slices sample the box at spacing 2ρ/n: their count inside is within one of 16·n/(2ρ).
  const auto slices = render_ideal(s, tf, voxels, range);
  const double ratio = slice_spacing_ratio(e, {}, 200);
  const double inside = 16.0 / ratio;
  CHECK(slices[centre + 3] >= 1 - std::pow(0.95, ratio * (std::floor(inside) - 1)) - 1e-12);
  CHECK(slices[centre + 3] <= 1 - std::pow(0.95, ratio * (std::ceil(inside) + 1)) + 1e-12);
}

TEST_CASE("ideal slice compositing of 8-bit data is within a few LSB of the 8-bit reference", "[reference][ideal]") {
  const Extent3 e{13, 10, 7};
  std::vector<uint8_t> v8(e.voxels());
  std::vector<float> vf(e.voxels());
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x) {
        const uint8_t v = uint8_t((x * 37 + y * 23 + z * 51) % 256);
        v8[e.index(x, y, z)] = v;
        vf[e.index(x, y, z)] = float(v);
      }
  SceneParams p;
  p.rotation_deg = {20, 35, 10};
  p.width = p.height = 40;
  const TransferFunction tf = transfer_preset("fire");
  const Scene s = make_scene(e, {}, tf, p);
  const auto ideal = to_rgba8(render_ideal(s, tf, vf, {0, 255}));
  const auto ref = render_frame(s, frame_volume_raw(e, v8));
  int worst = 0;
  for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(int(ideal[i]) - int(ref[i])));
  CHECK(worst <= 12);  // 8-bit table, 8-bit blending over ~20 slices, 8-bit filter weights
}
