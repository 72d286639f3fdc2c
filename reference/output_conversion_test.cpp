#include "reference/output_conversion.h"

#include <cmath>

#include <catch2/catch.hpp>

using namespace pvtc::reference;

TEST_CASE("a fetched 8-bit value written back unchanged converts to itself", "[output]") {
  for (int k = 0; k < 256; ++k) CHECK(unorm8_from_float(unorm8_to_float(uint8_t(k))) == k);
}

TEST_CASE("fragment output conversion: known values", "[output]") {
  CHECK(unorm8_from_float(0.5f) == 128);  // 127.5 rounds to even
  CHECK(unorm8_from_float(0.0f) == 0);
  CHECK(unorm8_from_float(1.0f) == 255);
  CHECK(unorm8_from_float(-1.0f) == 0);
  CHECK(unorm8_from_float(2.0f) == 255);
  CHECK(unorm8_from_float(std::nanf("")) == 0);
  CHECK(unorm8_from_float(1.0f / 255.0f) == 1);
}
