#include <catch2/catch.hpp>

#include <cmath>

#include "data/generators/noise.h"

using namespace pvtc::data;

TEST_CASE("value noise interpolates the lattice hash and stays in [-1, 1]") {
  for (int x = -3; x < 3; ++x)
    for (int y = -2; y < 2; ++y) CHECK(value_noise(float(x), float(y), 5.0f, 9) == hash_unit(x, y, 5, 9));
  float lo = 1, hi = -1;
  for (int i = 0; i < 20000; ++i) {
    float x = i * 0.0137f, y = i * 0.0071f - 30, z = std::sin(float(i)) * 10;
    float v = value_noise(x, y, z, 4), f = fbm(x, y, z, 4, 4);
    REQUIRE(v >= -1.0f);
    REQUIRE(v <= 1.0f);
    REQUIRE(f >= -1.0f);
    REQUIRE(f <= 1.0f);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(hi - lo > 1.0f);  // it does vary
}

TEST_CASE("value noise is continuous and the seed changes it") {
  float a = value_noise(1.2345f, 6.789f, -3.21f, 1);
  CHECK(std::fabs(value_noise(1.2346f, 6.789f, -3.21f, 1) - a) < 1e-3f);
  CHECK(value_noise(1.2345f, 6.789f, -3.21f, 2) != a);
}

TEST_CASE("the parameter generator is deterministic and uniform in range") {
  ParamRng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    double u = a.uniform(-2, 3);
    CHECK(u == b.uniform(-2, 3));
    CHECK(u >= -2);
    CHECK(u < 3);
  }
  CHECK(ParamRng(42).next() != c.next());
}
