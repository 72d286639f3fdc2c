#include <catch2/catch.hpp>

#include "data/generators/resample.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::data;

namespace {
double ramp(double x, double y, double z, double t) { return 2 * x + 3 * y - z + 5 + 10 * t; }

FloatAnimation ramp_animation(Extent3 e, uint32_t steps) {
  FloatAnimation a;
  a.extent = e;
  a.spacing = {1, 2, 0.5};
  for (uint32_t t = 0; t < steps; ++t) {
    a.steps.emplace_back(e.voxels());
    for (uint32_t k = 0; k < e.z; ++k)
      for (uint32_t j = 0; j < e.y; ++j)
        for (uint32_t i = 0; i < e.x; ++i) a.steps[t][e.index(i, j, k)] = float(ramp(i, j, k, t));
  }
  return a;
}
}  // namespace

TEST_CASE("trilinear resampling reproduces a linear ramp, up and down") {
  const Extent3 in{5, 4, 3};
  FloatAnimation a = ramp_animation(in, 2);
  for (Extent3 out : {Extent3{9, 7, 5}, Extent3{3, 2, 2}, Extent3{13, 4, 1}}) {
    FloatAnimation b = resample(a, out);
    REQUIRE(b.extent == out);
    REQUIRE(b.step_count() == 2);
    auto pos = [](uint32_t i, uint32_t n, uint32_t m) { return n > 1 ? double(i) * (m - 1) / (n - 1) : 0.5 * (m - 1); };
    for (uint32_t t = 0; t < 2; ++t)
      for (uint32_t k = 0; k < out.z; ++k)
        for (uint32_t j = 0; j < out.y; ++j)
          for (uint32_t i = 0; i < out.x; ++i)
            REQUIRE(b.steps[t][out.index(i, j, k)] ==
                    Approx(ramp(pos(i, out.x, in.x), pos(j, out.y, in.y), pos(k, out.z, in.z), t)).margin(1e-4));
  }
}

TEST_CASE("resampling keeps the physical length and the identity is exact") {
  FloatAnimation a = ramp_animation({5, 4, 3}, 1);
  FloatAnimation b = resample(a, {9, 7, 5});
  CHECK(b.spacing.x == Approx(0.5));
  CHECK(b.spacing.y == Approx(2.0 * 3 / 6));
  CHECK(b.spacing.z == Approx(0.25));
  CHECK(resample(a, a.extent).steps == a.steps);
}

TEST_CASE("quantize_resampled equals quantize(resample())") {
  FloatAnimation a = ramp_animation({6, 5, 4}, 3);
  a.steps[1][7] = -40;  // an outlier inside one step sets the range of the whole animation
  for (Extent3 out : {Extent3{11, 9, 7}, Extent3{6, 5, 4}, Extent3{3, 3, 2}}) {
    Animation expected = quantize(resample(a, out));
    Animation got = quantize_resampled(a, out);
    CHECK(got.extent == expected.extent);
    CHECK(got.range == expected.range);
    CHECK(got.spacing == expected.spacing);
    CHECK(got.steps == expected.steps);
  }
}

TEST_CASE("scaled_extent rounds each side and rejects bad factors") {
  CHECK(scaled_extent({128, 128, 128}, 2) == Extent3{256, 256, 256});
  CHECK(scaled_extent({104, 129, 129}, 2) == Extent3{208, 258, 258});
  CHECK(scaled_extent({41, 41, 41}, 0.5) == Extent3{21, 21, 21});
  CHECK(scaled_extent({3, 1, 2}, 0.1) == Extent3{1, 1, 1});
  CHECK_THROWS_AS(scaled_extent({1, 1, 1}, 0), UsageError);
  CHECK_THROWS_AS(scaled_extent({1, 1, 1}, -2), UsageError);
  CHECK_THROWS_AS(scaled_extent({4000000000u, 1, 1}, 2), UsageError);
}
