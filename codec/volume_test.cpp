#include <catch2/catch.hpp>

#include "codec/volume.h"

using namespace pvtc;

TEST_CASE("quantize normalises over the whole animation, rounding to nearest", "[codec][volume]") {
  FloatAnimation f;
  f.extent = {2, 1, 1};
  f.source_type = VoxelType::I16;
  f.steps = {{-100.f, 0.f}, {100.f, 50.f}};
  Animation a = quantize(f);
  CHECK(a.range.min == -100);
  CHECK(a.range.max == 100);
  CHECK(a.range.source_type == VoxelType::I16);
  CHECK(a.steps[0] == std::vector<uint8_t>{0, 128});    // 127.5 rounds to even: 128
  CHECK(a.steps[1] == std::vector<uint8_t>{255, 191});  // 191.25
  CHECK(a.range.to_original(255) == Approx(100));
}

TEST_CASE("quantize maps a constant animation to zero and rejects NaN", "[codec][volume]") {
  FloatAnimation f;
  f.extent = {1, 1, 2};
  f.steps = {{3.f, 3.f}};
  CHECK(quantize(f).steps[0] == std::vector<uint8_t>{0, 0});
  f.steps = {{3.f, NAN}};
  CHECK_THROWS_AS(quantize(f), std::invalid_argument);
}

TEST_CASE("validate names a step of the wrong size", "[codec][volume]") {
  Animation a;
  a.extent = {2, 2, 2};
  a.steps = {std::vector<uint8_t>(8), std::vector<uint8_t>(7)};
  CHECK_THROWS_WITH(a.validate(), Catch::Contains("step 1"));
}
