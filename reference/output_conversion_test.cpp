#include "reference/output_conversion.h"

#include <cmath>
#include <cstring>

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

TEST_CASE("softpipe's two-step conversion is RNE(x * 255)", "[output][softpipe]") {
  // Every 61st float in (0, 1), plus the halves (k + 0.5)/255 and their neighbours.
  uint64_t checked = 0, differing = 0;
  for (uint32_t bits = 1; bits < 0x3F800000u; bits += 61) {
    float x;
    std::memcpy(&x, &bits, sizeof x);
    ++checked;
    differing += unorm8_from_float_two_step(x) != unorm8_from_float(x);
  }
  for (int k = 0; k < 255; ++k) {
    const float h = (float(k) + 0.5f) / 255.0f;
    for (float x : {h, std::nextafter(h, 0.0f), std::nextafter(h, 1.0f)}) {
      ++checked;
      differing += unorm8_from_float_two_step(x) != unorm8_from_float(x);
    }
  }
  CHECK(checked > 17000000);
  CHECK(differing == 0);
  CHECK(unorm8_from_float_two_step(0.0f) == 0);
  CHECK(unorm8_from_float_two_step(-0.25f) == 0);
  CHECK(unorm8_from_float_two_step(std::nanf("")) == 0);
  CHECK(unorm8_from_float_two_step(1.0f) == 255);
  CHECK(unorm8_from_float_two_step(7.0f) == 255);
}
