#include <catch2/catch.hpp>

#include <cmath>

#include "codec/metrics.h"

using namespace pvtc;

TEST_CASE("voxel metrics: known values", "[codec][metrics]") {
  const std::vector<uint8_t> a{10, 20, 30, 40}, b{10, 22, 27, 40};
  const ErrorStats s = compare_voxels(a, b);
  CHECK(s.sse == 13);
  CHECK(s.max_abs == 3);
  CHECK(s.rmse() == Approx(std::sqrt(13.0 / 4)));
  CHECK(s.psnr() == Approx(10 * std::log10(255.0 * 255.0 * 4 / 13)));
  CHECK(std::isinf(compare_voxels(a, a).psnr()));
  CHECK_THROWS_AS(compare_voxels(a, std::vector<uint8_t>(3)), std::invalid_argument);
}

TEST_CASE("animation metrics: per step, overall and the PSNR spread", "[codec][metrics]") {
  Animation o, d;
  o.extent = d.extent = {2, 1, 1};
  o.steps = {{0, 0}, {0, 0}, {0, 0}};
  d.steps = {{1, 1}, {2, 2}, {0, 0}};
  const AnimationStats s = compare_animations(o, d);
  REQUIRE(s.steps.size() == 3);
  CHECK(s.overall.sse == 10);
  CHECK(s.overall.max_abs == 2);
  CHECK(s.psnr_spread() == Approx(20 * std::log10(2.0)));  // identical steps are left out
  CHECK(s.psnr_stddev() == Approx(10 * std::log10(2.0)));
  CHECK(s.psnr_jitter() == 0);  // two finite steps only
  AnimationStats alt;           // PSNR 40, 50, 40, 50: second differences ±10
  for (uint64_t sse : {650ull, 65ull, 650ull, 65ull}) alt.steps.push_back({100, sse, 1});
  CHECK(alt.psnr_jitter() == Approx(10.0).epsilon(0.001));
}

TEST_CASE("block error maps cover partial edge blocks with their real voxels only", "[codec][metrics]") {
  const Extent3 e{5, 4, 1};
  std::vector<uint8_t> o(20, 0), d(20, 0);
  d[4] = 6;  // x = 4, y = 0: block (1, 0)
  const BlockMap m = block_error_map(e, o, d);
  CHECK(m.bx == 2);
  CHECK(m.by == 1);
  CHECK(m.at(0, 0, 0).sse == 0);
  CHECK(m.at(1, 0, 0).count == 4);
  CHECK(m.at(1, 0, 0).max_abs == 6);
}
