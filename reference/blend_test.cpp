#include "reference/blend.h"

#include <vector>

#include <catch2/catch.hpp>

#include "reference/fixed8_color.h"
#include "reference/transfer_table.h"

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

#if defined(__SSE2__)
TEST_CASE("the four-lane blend equals the per-channel model for every source alpha and destination value", "[blend]") {
  for (int a = 0; a < 256; ++a)
    for (int d = 0; d < 256; ++d) {
      // Source colours that push the sum past 255 and keep it below.
      const Texel src{uint8_t(255 - a), uint8_t(a / 2), uint8_t((a * 7 + d) & 255), uint8_t(a)};
      const Texel dst{uint8_t(d), uint8_t(255 - d), uint8_t((d * 13) & 255), uint8_t(d)};
      const __m128i once = blend_over_lanes(texel_lanes(src), texel_lanes(dst));
      REQUIRE(fixed8_texel({once}) == blend_premultiplied_over(src, dst));
      // Blended once more, the first result is the destination: its lanes must hold the saturated bytes.
      const Texel next{uint8_t(d / 3), uint8_t(a / 3), 7, uint8_t((a + d) / 2)};
      REQUIRE(fixed8_texel({blend_over_lanes(texel_lanes(next), once)}) ==
              blend_premultiplied_over(next, blend_premultiplied_over(src, dst)));
    }
}
#endif

TEST_CASE("the four-lane transfer lookup equals the per-channel model for every weight", "[blend]") {
  // Over an empty destination the blend returns its source, so fixed8_over() from clear is the lookup.
  std::vector<Texel> table(kTransferTableSize);
  uint64_t weights = 0;
  for (int lo = 0; lo < 256; lo += 3)
    for (int hi = 0; hi < 256; hi += 5) {
      table[10] = {uint8_t(lo), uint8_t(hi), uint8_t(255 - lo), uint8_t(lo ^ hi)};
      table[11] = {uint8_t(hi), uint8_t(lo), uint8_t(255 - hi), uint8_t(hi)};
      for (int w = 0; w < 256; ++w) {
        const float s = (10.5f + float(w) / 256.0f) / float(kTransferTableSize);  // taps 10 and 11, weight ≈ w
        REQUIRE(fixed8_texel(fixed8_over(table.data(), s, Fixed8Color{})) == transfer_lookup_fast(table.data(), s));
        weights += clamp_taps(s, float(kTransferTableSize) * 256.0f, int32_t(kTransferTableSize)).i0 == 10;
      }
    }
  CHECK(weights > 256 * 86 * 52 * 9 / 10);  // the taps are those two entries nearly everywhere
}
