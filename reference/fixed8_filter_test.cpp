#include "reference/fixed8_filter.h"

#include <algorithm>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

using namespace pvtc::reference;

TEST_CASE("linear_taps: texel centres, midpoints and edges worked by hand", "[filter]") {
  // size 4, scale 1024: s = 0.375 is texel 1's centre -> x = 384, u = 256.
  AxisTaps t = linear_taps(0.375f, 4, Wrap::ClampToEdge);
  CHECK(t.i0 == 1);
  CHECK(t.i1 == 2);
  CHECK(t.w == 0);
  // s = 0.25 lies half-way between texels 0 and 1: u = 128.
  t = linear_taps(0.25f, 4, Wrap::ClampToEdge);
  CHECK((t.i0 == 0 && t.i1 == 1 && t.w == 128));
  // s = 0: u = -128, i0 = -1 (flooring shift), w = 128; both taps clamp to 0, REPEAT wraps i0 to 3.
  t = linear_taps(0.0f, 4, Wrap::ClampToEdge);
  CHECK((t.i0 == 0 && t.i1 == 0 && t.w == 128));
  t = linear_taps(0.0f, 4, Wrap::Repeat);
  CHECK((t.i0 == 3 && t.i1 == 0 && t.w == 128));
  // s = 1: u = 896, i0 = 3, i1 = 4 clamps to 3 (REPEAT: 0).
  t = linear_taps(1.0f, 4, Wrap::ClampToEdge);
  CHECK((t.i0 == 3 && t.i1 == 3 && t.w == 128));
  t = linear_taps(1.0f, 4, Wrap::Repeat);
  CHECK((t.i0 == 3 && t.i1 == 0 && t.w == 128));
  // Far outside: s = -2.5 on size 4 -> x = -2560, u = -2688, i0 = -11, w = 128.
  t = linear_taps(-2.5f, 4, Wrap::Repeat);
  CHECK((t.i0 == 1 && t.i1 == 2 && t.w == 128));
}

TEST_CASE("REPEAT on a non-power-of-two size wraps the float coordinate first (llvmpipe)", "[filter]") {
  // size 3, s = −0.1: fract = 0.9, 0.9 · 3 · 256 = 691.2 -> 691, u = 563: i0 = 2, w = 51, i1 wraps to 0.
  AxisTaps t = linear_taps(-0.1f, 3, Wrap::Repeat);
  CHECK((t.i0 == 2 && t.i1 == 0 && t.w == 51));
  // s = 0 and s = 1: fract 0, u = −128, i0 < 0 becomes the last texel.
  for (float s : {0.0f, 1.0f, 5.0f}) {
    t = linear_taps(s, 3, Wrap::Repeat);
    CHECK((t.i0 == 2 && t.i1 == 0 && t.w == 128));
  }
  // s = 0.5: the centre of texel 1.
  t = linear_taps(0.5f, 3, Wrap::Repeat);
  CHECK((t.i0 == 1 && t.i1 == 2 && t.w == 0));
  CHECK(nearest_tap(-0.1f, 3, Wrap::Repeat) == 2);  // trunc(0.9 · 3)
  CHECK(nearest_tap(2.5f, 3, Wrap::Repeat) == 1);   // trunc(0.5 · 3)
  // Taps always inside the texture.
  for (int i = -3000; i < 3000; ++i) {
    t = linear_taps(i * 0.00137f, 5, Wrap::Repeat);
    REQUIRE((t.i0 >= 0 && t.i0 < 5 && t.i1 >= 0 && t.i1 < 5 && t.w < 256));
    REQUIRE((nearest_tap(i * 0.00137f, 5, Wrap::Repeat) >= 0 && nearest_tap(i * 0.00137f, 5, Wrap::Repeat) < 5));
  }
}

TEST_CASE("linear_taps rounds the scaled coordinate half to even", "[filter]") {
  // size 1, scale 256: s · 256 = 128.5 rounds to 128 (even), 129.5 to 130.
  CHECK(linear_taps(128.5f / 256, 1, Wrap::Repeat).w == 0);
  CHECK(linear_taps(129.5f / 256, 1, Wrap::Repeat).w == 2);
  constexpr FilterPrecision floor_model{"floor", 8, CoordRounding::Floor, LerpRounding::HalfUp, 0, true, true};
  CHECK(linear_taps(128.5f / 256, 1, Wrap::Repeat, floor_model).w == 0);
  CHECK(linear_taps(129.5f / 256, 1, Wrap::Repeat, floor_model).w == 1);
}

TEST_CASE("lerp_fixed: known values", "[filter]") {
  CHECK(lerp_fixed(0, 17, 200) == 17);
  CHECK(lerp_fixed(128, 0, 255) == 128);  // (128·255 + 128) >> 8
  CHECK(lerp_fixed(128, 255, 0) == 128);  // 255 + ((−32640 + 128) >> 8) = 255 − 127
  CHECK(lerp_fixed(1, 0, 255) == 1);
  CHECK(lerp_fixed(1, 255, 0) == 254);    // (−127) >> 8 = −1: the shift floors
  CHECK(lerp_fixed(255, 0, 255) == 254);  // the largest weight never reaches b
  constexpr FilterPrecision trunc{"floor-lerp", 8, CoordRounding::NearestEven, LerpRounding::Floor, 0, true, true};
  CHECK(lerp_fixed(128, 0, 255, trunc) == 127);
}

TEST_CASE("lerp_fixed stays between its endpoints and is monotonic in w", "[filter]") {
  for (int a = 0; a < 256; ++a)
    for (int b = 0; b < 256; ++b) {
      int prev = a;
      for (uint32_t w = 0; w < 256; ++w) {
        const int v = lerp_fixed(w, uint8_t(a), uint8_t(b));
        REQUIRE(v >= std::min(a, b));
        REQUIRE(v <= std::max(a, b));
        REQUIRE((b >= a ? v >= prev : v <= prev));
        prev = v;
      }
    }
}

TEST_CASE("nearest_tap: floor of s · size, wrapped", "[filter]") {
  CHECK(nearest_tap(0.5f, 4, Wrap::ClampToEdge) == 2);
  CHECK(nearest_tap(0.2499f, 4, Wrap::ClampToEdge) == 0);
  CHECK(nearest_tap(-0.1f, 4, Wrap::ClampToEdge) == 0);
  CHECK(nearest_tap(-0.1f, 4, Wrap::Repeat) == 3);
  CHECK(nearest_tap(1.0f, 4, Wrap::ClampToEdge) == 3);
  CHECK(nearest_tap(1.0f, 4, Wrap::Repeat) == 0);
}

TEST_CASE("sampling at texel centres returns the texel; a constant texture is constant", "[filter]") {
  const uint32_t w = 5, h = 3, d = 4;
  std::vector<uint8_t> data(w * h * d * 4);
  std::mt19937 rng(7);
  for (auto& v : data) v = uint8_t(rng());
  const TextureView t{data.data(), 4, w, h, d};
  for (uint32_t k = 0; k < d; ++k)
    for (uint32_t j = 0; j < h; ++j)
      for (uint32_t i = 0; i < w; ++i) {
        // (i + 0.5) / w times w·256 is within rounding of (i + 0.5)·256, an integer: the weight is 0.
        const float s = (i + 0.5f) / w, tc = (j + 0.5f) / h, r = (k + 0.5f) / d;
        CHECK(sample_bilinear(t, s, tc, k, Wrap::ClampToEdge) == t.texel(i, j, k));
        CHECK(sample_trilinear(t, s, tc, r, Wrap::ClampToEdge) == t.texel(i, j, k));
        CHECK(sample_nearest(t, s, tc, r, Wrap::ClampToEdge) == t.texel(i, j, k));
      }
  std::vector<uint8_t> flat(w * h * d, 93);
  const TextureView c{flat.data(), 1, w, h, d};
  std::uniform_real_distribution<float> u(-2.0f, 3.0f);
  for (int n = 0; n < 1000; ++n) {
    const Texel v = sample_trilinear(c, u(rng), u(rng), u(rng), Wrap::Repeat);
    CHECK(v == Texel{93, 0, 0, 255});  // R8 reads as (r, 0, 0, 1)
  }
}

TEST_CASE("bilinear is x first, then y, rounding after each lerp", "[filter]") {
  // 2x2 R8 texture t00 = 172, t10 = 106, t01 = 92, t11 = 76 at s = 0.5 (wx = 128), t = 0.375 (wy = 64):
  // row0 = 172 + ((128·−66 + 128) >> 8) = 139, row1 = 92 + ((128·−16 + 128) >> 8) = 84,
  // result = 139 + ((64·−55 + 128) >> 8) = 125. Filtering y first would give 126.
  const uint8_t data[4] = {172, 106, 92, 76};
  const TextureView t{data, 1, 2, 2, 1};
  const AxisTaps y = linear_taps(0.375f, 2, Wrap::ClampToEdge);
  REQUIRE((y.i0 == 0 && y.i1 == 1 && y.w == 64));
  CHECK(sample_bilinear(t, 0.5f, 0.375f, 0, Wrap::ClampToEdge)[0] == 125);
}

TEST_CASE("1D linear lookup on a ramp returns the ramp at texel centres and clamps at the ends", "[filter]") {
  std::vector<uint8_t> ramp(256 * 4);
  for (int i = 0; i < 256; ++i)
    for (int c = 0; c < 4; ++c) ramp[i * 4 + c] = uint8_t(i);
  const TextureView t{ramp.data(), 4, 256, 1, 1};
  for (int i = 0; i < 256; ++i) CHECK(sample_linear_1d(t, (i + 0.5f) / 256, Wrap::ClampToEdge)[0] == i);
  CHECK(sample_linear_1d(t, 0.0f, Wrap::ClampToEdge)[0] == 0);
  CHECK(sample_linear_1d(t, 1.0f, Wrap::ClampToEdge)[0] == 255);
  CHECK(sample_linear_1d(t, -5.0f, Wrap::ClampToEdge)[0] == 0);
  CHECK(sample_linear_1d(t, 7.0f, Wrap::ClampToEdge)[0] == 255);
}
