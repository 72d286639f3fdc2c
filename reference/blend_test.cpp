#include "reference/blend.h"

#include <catch2/catch.hpp>

using namespace pvtc::reference;

TEST_CASE("blend_mul equals round(a·b/255) except for 24 pairs where it is one lower", "[blend]") {
  int lower = 0, other = 0;
  for (int a = 0; a < 256; ++a)
    for (int b = 0; b < 256; ++b) {
      const int exact = (2 * a * b + 255) / 510;  // round(a·b/255); never an exact half (255 is odd)
      const int m = blend_mul(uint8_t(a), uint8_t(b));
      if (m == exact - 1)
        ++lower;
      else if (m != exact)
        ++other;
    }
  CHECK(lower == 24);
  CHECK(other == 0);
}

TEST_CASE("blend_mul: identities", "[blend]") {
  for (int b = 0; b < 256; ++b) {
    CHECK(blend_mul(255, uint8_t(b)) == b);
    CHECK(blend_mul(uint8_t(b), 255) == b);
    CHECK(blend_mul(0, uint8_t(b)) == 0);
  }
}

TEST_CASE("premultiplied and straight over: known values", "[blend]") {
  const Texel dst{10, 100, 200, 255};
  CHECK(blend_premultiplied_over({1, 2, 3, 255}, dst) == Texel{1, 2, 3, 255});  // opaque source replaces
  CHECK(blend_premultiplied_over({0, 0, 0, 0}, dst) == dst);                    // empty source keeps dst
  CHECK(blend_premultiplied_over({200, 0, 0, 10}, {255, 0, 0, 0})[0] == 255);   // 200 + 245 saturates
  // straight: src (255, 0, 0) at alpha 128 over white: r = M(255,128) + M(255,127) = 128 + 127,
  // alpha = M(128,128) + M(255,127) = 64 + 127.
  CHECK(blend_alpha_over({255, 0, 0, 128}, {255, 255, 255, 255}) == Texel{255, 127, 127, 191});
  // alpha channel: M(128,128) + M(255,127) = 64 + 127.
  CHECK(blend_alpha_over({255, 0, 0, 128}, {0, 0, 0, 255})[3] == 191);
}
