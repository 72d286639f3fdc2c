#include "reference/filter_bounds.h"

#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/exact_filter.h"
#include "reference/fixed8_filter.h"

using namespace pvtc::reference;

TEST_CASE("bounds of a constant texture are the constant widened by the threshold", "[bounds]") {
  const std::vector<uint8_t> flat(6 * 5, 77);
  const TextureView t{flat.data(), 1, 6, 5, 1};
  const FilterBounds b = linear_filter_bounds(t, 2, 0.31f, -0.7f, 0, 0, Wrap::Repeat);
  CHECK(b.lo[0] == 77 - 2);
  CHECK(b.hi[0] == 77 + 2);
  CHECK(b.contains({77, 0, 0, 255}));
  CHECK(!b.contains({80, 0, 0, 255}));
  CHECK(b.clamp({90, 0, 0, 255}) == Texel{79, 0, 0, 255});
}

TEST_CASE("the llvmpipe model and the float model lie within the D3D11-minimum bounds", "[bounds]") {
  const uint32_t w = 9, h = 6, d = 5;
  std::vector<uint8_t> data(w * h * d * 4);
  std::mt19937 rng(5);
  for (auto& v : data) v = uint8_t(rng());
  const TextureView t{data.data(), 4, w, h, d};
  std::uniform_real_distribution<float> u(-0.5f, 1.5f);
  int outside_fixed = 0, outside_float = 0, inside_shifted = 0;
  for (int n = 0; n < 5000; ++n) {
    const float s = u(rng), tc = u(rng), r = u(rng);
    const FilterBounds b2 = linear_filter_bounds(t, 2, s, tc, 0, 3, Wrap::ClampToEdge);
    const FilterBounds b3 = linear_filter_bounds(t, 3, s, tc, r, 0, Wrap::ClampToEdge);
    outside_fixed += !b2.contains(sample_bilinear(t, s, tc, 3, Wrap::ClampToEdge));
    outside_fixed += !b3.contains(sample_trilinear(t, s, tc, r, Wrap::ClampToEdge));
    const FloatTexel f = sample_bilinear_float(t, s, tc, 3, Wrap::ClampToEdge);
    Texel rounded, shifted;
    for (int c = 0; c < 4; ++c) {
      rounded[c] = uint8_t(std::lround(f[c]));
      shifted[c] = uint8_t(std::min(255L, std::lround(f[c]) + 8));
    }
    outside_float += !b2.contains(rounded);
    inside_shifted += b2.contains(shifted);
  }
  CHECK(outside_fixed == 0);
  CHECK(outside_float == 0);
  // Shifting every channel by 8 LSB leaves the bounds, except where neighbouring texels differ a lot.
  CHECK(inside_shifted < 5000 / 2);
}
