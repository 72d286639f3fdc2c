// The heat-map scale, the error mask and the per-block error maps on known differences.
#include "compare/error_maps.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "compare/synthetic_test.h"

using namespace pvtc::compare;
using Rgb = std::array<uint8_t, 3>;

namespace {
Rgb rgb_at(const Image& img, int x, int y) {
  return {uint8_t(img.at(x, y, 0)), uint8_t(img.at(x, y, 1)), uint8_t(img.at(x, y, 2))};
}
}  // namespace

TEST_CASE("heat-map bands are half-open powers of two") {
  CHECK(heat_colour(0) == Rgb{0, 0, 0});
  CHECK(heat_colour(1e-9) == Rgb{0, 0, 255});
  CHECK(heat_colour(1) == Rgb{0, 0, 255});
  CHECK(heat_colour(1.5) == Rgb{0, 255, 255});
  CHECK(heat_colour(2) == Rgb{0, 255, 255});
  CHECK(heat_colour(3) == Rgb{0, 255, 0});
  CHECK(heat_colour(4) == Rgb{0, 255, 0});
  CHECK(heat_colour(8) == Rgb{255, 255, 0});
  CHECK(heat_colour(16) == Rgb{255, 128, 0});
  CHECK(heat_colour(32) == Rgb{255, 0, 0});
  CHECK(heat_colour(33) == Rgb{255, 255, 255});
  CHECK(heat_colour(255) == Rgb{255, 255, 255});
  // The table is ordered and ends unbounded.
  auto scale = heat_scale();
  for (size_t i = 1; i < scale.size(); ++i) CHECK(scale[i].upper > scale[i - 1].upper);
  CHECK(std::isinf(scale.back().upper));
}

TEST_CASE("heat map and error mask mark the differing pixels") {
  Image a = test::constant(6, 5, 4, SampleType::u8, 100);
  Image b = a;
  b.at(2, 3, 3) = 103;  // 3 LSB in alpha
  b.at(4, 0, 0) = 40;   // 60 LSB in red
  const Image heat = heat_map(a, b);
  CHECK(heat.channels() == 3);
  CHECK(heat.type() == SampleType::u8);
  CHECK(rgb_at(heat, 0, 0) == Rgb{0, 0, 0});
  CHECK(rgb_at(heat, 2, 3) == Rgb{0, 255, 0});
  CHECK(rgb_at(heat, 4, 0) == Rgb{255, 255, 255});

  const Image mask = error_mask(a, b, 3);  // within 3: green, over: red
  CHECK(rgb_at(mask, 0, 0) == Rgb{0, 255, 0});
  CHECK(rgb_at(mask, 2, 3) == Rgb{0, 255, 0});
  CHECK(rgb_at(mask, 4, 0) == Rgb{255, 0, 0});
  CHECK(rgb_at(error_mask(a, b, 2.5), 2, 3) == Rgb{255, 0, 0});
}

TEST_CASE("block errors: max and RMSE per block, partial edge blocks") {
  Image a = test::constant(10, 6, 2, SampleType::u8, 0);  // 3 x 2 blocks of 4x4, the last column and row partial
  Image b = a;
  b.at(5, 2, 1) = 8;  // block (1, 0)
  b.at(9, 5, 0) = 6;  // block (2, 1): 2x2 pixels, 8 samples
  b.at(8, 4, 0) = 2;
  const BlockErrors e = block_errors(a, b, 4);
  REQUIRE(e.blocks_x == 3);
  REQUIRE(e.blocks_y == 2);
  CHECK(e.max_at(1, 0) == 8);
  CHECK(e.rmse_at(1, 0) == Approx(std::sqrt(64.0 / 32.0)));
  CHECK(e.max_at(2, 1) == 6);
  CHECK(e.rmse_at(2, 1) == Approx(std::sqrt((36.0 + 4.0) / 8.0)));
  CHECK(e.max_at(0, 0) == 0);
  CHECK(e.max_at(0, 1) == 0);

  const auto worst = worst_blocks(e, 10);
  REQUIRE(worst.size() == 2);  // only blocks with an error
  CHECK(worst[0].bx == 1);
  CHECK(worst[0].by == 0);
  CHECK(worst[1].bx == 2);
  CHECK(worst_blocks(e, 1).size() == 1);

  const Image map = block_map(e, 10, 6, BlockMetric::max);
  CHECK(rgb_at(map, 4, 0) == Rgb{255, 255, 0});  // the whole block (1, 0) shows max 8: yellow
  CHECK(rgb_at(map, 7, 3) == Rgb{255, 255, 0});
  CHECK(rgb_at(map, 8, 4) == Rgb{255, 255, 0});  // max 6: yellow
  CHECK(rgb_at(map, 3, 3) == Rgb{0, 0, 0});
  const Image rmap = block_map(e, 10, 6, BlockMetric::rmse);
  CHECK(rgb_at(rmap, 4, 0) == Rgb{0, 255, 255});  // RMSE sqrt 2: cyan
  CHECK(rgb_at(rmap, 8, 4) == Rgb{0, 255, 0});    // RMSE sqrt 5: green

  CHECK_THROWS_AS(block_errors(a, b, 0), std::invalid_argument);
  const BlockErrors ones = block_errors(a, b, 1);
  CHECK(ones.blocks_x == 10);
  CHECK(ones.max_at(5, 2) == 8);
}

TEST_CASE("worst blocks: ties broken by RMSE, then scan order") {
  Image a = test::constant(8, 8, 1, SampleType::u8, 0);
  Image b = a;
  b.at(0, 0, 0) = 5;  // block (0,0): max 5, one sample
  b.at(4, 4, 0) = 5;  // block (1,1): max 5 and another error: larger RMSE
  b.at(5, 5, 0) = 1;
  b.at(4, 0, 0) = 5;  // block (1,0): same as (0,0), later in scan order
  const auto w = worst_blocks(block_errors(a, b, 4), 10);
  REQUIRE(w.size() == 3);
  CHECK((w[0].bx == 1 && w[0].by == 1));
  CHECK((w[1].bx == 0 && w[1].by == 0));
  CHECK((w[2].bx == 1 && w[2].by == 0));
}
