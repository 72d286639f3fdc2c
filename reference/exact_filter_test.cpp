#include "reference/exact_filter.h"

#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/fixed8_filter.h"

using namespace pvtc::reference;

TEST_CASE("float filter: texel centres, midpoints, clamping", "[filter]") {
  const uint8_t data[4] = {10, 20, 30, 41};
  const TextureView t{data, 1, 4, 1, 1};
  CHECK(sample_linear_1d_float(t, 0.375, Wrap::ClampToEdge)[0] == 20.0);
  CHECK(sample_linear_1d_float(t, 0.25, Wrap::ClampToEdge)[0] == 15.0);
  CHECK(sample_linear_1d_float(t, 0.0, Wrap::ClampToEdge)[0] == 10.0);
  CHECK(sample_linear_1d_float(t, 1.0, Wrap::ClampToEdge)[0] == 41.0);
  CHECK(sample_linear_1d_float(t, 1.0, Wrap::Repeat)[0] == 25.5);  // half-way between texel 3 and texel 0
}

TEST_CASE("the fixed-point model stays within its rounding bound of the float model", "[filter]") {
  // Per lerp: weight quantisation (half a 1/256 step of at most 255) plus 0.5 of rounding; lerps do not
  // amplify earlier errors. So at most 1 LSB per axis.
  const uint32_t w = 7, h = 6, d = 5;
  std::vector<uint8_t> data(w * h * d * 4);
  std::mt19937 rng(11);
  for (auto& v : data) v = uint8_t(rng());
  const TextureView t{data.data(), 4, w, h, d};
  std::uniform_real_distribution<float> u(-0.5f, 1.5f);
  double worst2 = 0, worst3 = 0;
  for (int n = 0; n < 20000; ++n) {
    const float s = u(rng), tc = u(rng), r = u(rng);
    const Texel f2 = sample_bilinear(t, s, tc, 2, Wrap::ClampToEdge);
    const FloatTexel e2 = sample_bilinear_float(t, s, tc, 2, Wrap::ClampToEdge);
    const Texel f3 = sample_trilinear(t, s, tc, r, Wrap::Repeat);
    const FloatTexel e3 = sample_trilinear_float(t, s, tc, r, Wrap::Repeat);
    for (int c = 0; c < 4; ++c) {
      worst2 = std::max(worst2, std::abs(f2[c] - e2[c]));
      worst3 = std::max(worst3, std::abs(f3[c] - e3[c]));
    }
  }
  CHECK(worst2 <= 2.0);
  CHECK(worst3 <= 3.0);
}
