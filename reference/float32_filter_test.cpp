#include "reference/float32_filter.h"

#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/blend.h"
#include "reference/exact_filter.h"

using namespace pvtc::reference;

TEST_CASE("float32 taps: texel centres, clamping before the half-texel shift", "[filter][softpipe]") {
  const FloatTaps centre = float_taps_clamp(2.5f / 4.0f, 4);
  CHECK(centre.i0 == 2);
  CHECK(centre.i1 == 3);
  CHECK(centre.w == 0.0f);
  const FloatTaps below = float_taps_clamp(-0.7f, 4);  // clamped to 0, then −0.5: both taps texel 0
  CHECK(below.i0 == 0);
  CHECK(below.i1 == 0);
  const FloatTaps above = float_taps_clamp(1.3f, 4);  // clamped to 4, then 3.5
  CHECK(above.i0 == 3);
  CHECK(above.i1 == 3);
  CHECK(above.w == 0.5f);
  CHECK(float_taps_clamp(std::nanf(""), 4).i0 == 0);
}

TEST_CASE("the float32 filter is the exact float filter up to fp32 rounding", "[filter][softpipe]") {
  std::mt19937_64 rng(3);
  std::vector<uint8_t> data(7 * 5 * 3 * 4);
  for (auto& b : data) b = uint8_t(rng());
  const TextureView t{data.data(), 4, 7, 5, 3};
  std::uniform_real_distribution<float> u(-0.2f, 1.2f);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const float s = u(rng), tc = u(rng), r = u(rng);
    const ColorF f = sample_trilinear_f32(t, s, tc, r);
    const FloatTexel d = sample_trilinear_float(t, s, tc, r, Wrap::ClampToEdge);
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(f[c]) * 255.0 - d[c]));
  }
  CHECK(worst > 0);     // fp32, not double: the model is not the exact one
  CHECK(worst < 1e-3);  // in 8-bit units
}

TEST_CASE("the float32 blend: over a cleared target, clamps, and the 8-bit result", "[blend][softpipe]") {
  const ColorF clear{0, 0, 0, 0};
  const ColorF s{0.5f, 0.25f, 0.0f, 0.5f};
  CHECK(blend_premultiplied_over_f32(s, clear) == s);
  const ColorF over = blend_premultiplied_over_f32(s, {1, 1, 1, 1});
  CHECK(over[0] == 1.0f);  // 0.5 + 1·0.5
  CHECK(over[1] == 0.75f);
  CHECK(blend_premultiplied_over_f32({2, -1, 0.5f, 0}, {0.25f, 0.25f, 0.25f, 0.25f}) == ColorF{1, 0.25f, 0.75f, 0.25f});
  // Against the 8-bit blend on exact inputs: one rounding at the end is round(a·b/255) exactly.
  for (int d = 0; d < 256; d += 5)
    for (int a = 0; a < 256; a += 3) {
      const Texel st{0, 0, 0, uint8_t(a)}, dt{uint8_t(d), uint8_t(d), uint8_t(d), uint8_t(d)};
      const Texel f = to_unorm8_two_step(blend_premultiplied_over_f32(to_float(st), to_float(dt)));
      const int want = (2 * d * (255 - a) + 255) / 510;
      CHECK(int(f[0]) == want);
    }
}
