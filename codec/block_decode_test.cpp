#include <catch2/catch.hpp>

#include <vector>

#include "codec/block_decode.h"
#include "codec/palette.h"

using namespace pvtc;

// Known-value tables in the manner of Mesa's util/format tests: packed bytes → texels, computed by hand
// from the formulas of SPEC §2/§3.
namespace {
struct Bc1Case {
  DecodeProfile profile;
  uint8_t bytes[8];
  Rgba8 texels[4];  // texels 0..3 (the first row); rows repeat with codes 0xE4 = 3,2,1,0 from the top bits
};

// c0 = 0xF800 (pure red 31,0,0) > c1 = 0x001F (pure blue): 4-colour; codes per row 0,1,2,3.
// ideal: P2 = (2·255 + 0)/3 = 170 and (0 + 2·0)/3... per channel R: 170, 85; B: 85, 170.
// llvmpipe: R: 255 + ((85·−255) >> 8) = 255 − 85 = 170, 255 + ((170·−255) >> 8) = 85; B: (85·255) >> 8 = 84, 169.
// nvidia R/B from raw fields: ((2·31 + 0)·22)/8 = 170, ((31 + 0)·22)/8 = 85; B the other way round.
// c0 = 0x001F < c1 = 0xF800: 3-colour; midpoint ideal (255 + 0)/2 = 127, llvmpipe (255 + 0 + 1) >> 1 = 128,
// nvidia ((31 + 0)·33)/8 = 127; code 3 black.
const Bc1Case kBc1Cases[] = {
    {DecodeProfile::Ideal,
     {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{255, 0, 0, 255}, {0, 0, 255, 255}, {170, 0, 85, 255}, {85, 0, 170, 255}}},
    {DecodeProfile::Llvmpipe,
     {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{255, 0, 0, 255}, {0, 0, 255, 255}, {170, 0, 84, 255}, {85, 0, 169, 255}}},
    {DecodeProfile::Nvidia,
     {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{255, 0, 0, 255}, {0, 0, 255, 255}, {170, 0, 85, 255}, {85, 0, 170, 255}}},
    {DecodeProfile::Ideal,
     {0x1F, 0x00, 0x00, 0xF8, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 0, 255, 255}, {255, 0, 0, 255}, {127, 0, 127, 255}, {0, 0, 0, 255}}},
    {DecodeProfile::Llvmpipe,
     {0x1F, 0x00, 0x00, 0xF8, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 0, 255, 255}, {255, 0, 0, 255}, {128, 0, 128, 255}, {0, 0, 0, 255}}},
    {DecodeProfile::Nvidia,
     {0x1F, 0x00, 0x00, 0xF8, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 0, 255, 255}, {255, 0, 0, 255}, {127, 0, 127, 255}, {0, 0, 0, 255}}},
    // Green: c0 = 0x07E0 (G 63) > c1 = 0. nvidia G: d = −255, P2 = (65280 − 63 + 128 − 20400)/256 = 175,
    // P3 = (0 + 63 + 128 + 20400)/256 = 80; ideal 170, 85; amd (43·255 + 32) >> 6 = 171, 84.
    {DecodeProfile::Nvidia,
     {0xE0, 0x07, 0x00, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 255, 0, 255}, {0, 0, 0, 255}, {0, 175, 0, 255}, {0, 80, 0, 255}}},
    {DecodeProfile::Ideal,
     {0xE0, 0x07, 0x00, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 255, 0, 255}, {0, 0, 0, 255}, {0, 170, 0, 255}, {0, 85, 0, 255}}},
    {DecodeProfile::Amd,
     {0xE0, 0x07, 0x00, 0x00, 0xE4, 0xE4, 0xE4, 0xE4},
     {{0, 255, 0, 255}, {0, 0, 0, 255}, {0, 171, 0, 255}, {0, 84, 0, 255}}},
};
}  // namespace

TEST_CASE("BC1 known values: packed bytes to texels", "[codec][decode]") {
  for (const auto& c : kBc1Cases) {
    INFO("profile " << to_string(c.profile) << " c0 " << int(c.bytes[0] | c.bytes[1] << 8));
    Rgba8 out[16];
    decode_bc1_block(c.bytes, c.profile, out);
    for (int i = 0; i < 16; ++i) {
      INFO("texel " << i);
      const Rgba8& want = c.texels[i % 4];
      CHECK((out[i].r == want.r && out[i].g == want.g && out[i].b == want.b && out[i].a == want.a));
    }
  }
}

TEST_CASE("BC1 code bits: texel i uses bits 2i+1..2i", "[codec][decode]") {
  // codes word 0x0000001B: texel 0 → 3, texel 1 → 2, texel 2 → 1, texel 3.. → 0
  const uint8_t b[8] = {0x00, 0xF8, 0x1F, 0x00, 0x1B, 0x00, 0x00, 0x00};
  Rgba8 out[16];
  decode_bc1_block(b, DecodeProfile::Ideal, out);
  CHECK(out[0].r == 85);
  CHECK(out[1].r == 170);
  CHECK(out[2].r == 0);
  CHECK(out[2].b == 255);
  for (int i = 3; i < 16; ++i) CHECK(out[i].r == 255);
}

TEST_CASE("BC2 known values: explicit alpha and always 4-colour colour", "[codec][decode]") {
  // alpha nibbles 0..15 in texel order (low nibble first); colour c0 = blue < c1 = red, all codes 3.
  // In BC1 that would be black; in BC2 it is P3 = (E0 + 2·E1)/3: R 170, B 85 (ideal).
  const uint8_t b[16] = {0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC, 0xFE,
                         0x1F, 0x00, 0x00, 0xF8, 0xFF, 0xFF, 0xFF, 0xFF};
  Rgba8 out[16];
  decode_bc2_block(b, DecodeProfile::Ideal, out);
  for (int i = 0; i < 16; ++i) {
    INFO("texel " << i);
    CHECK(int(out[i].a) == 17 * i);
    CHECK((out[i].r == 170 && out[i].g == 0 && out[i].b == 85));
  }
  decode_bc2_block(b, DecodeProfile::Llvmpipe, out);  // E0 = 0, E1 = 255 in R: 0 + (170·255 >> 8) = 169
  CHECK((out[5].r == 169 && out[5].b == 85));         // B: 255 + (170·−255 >> 8) = 255 − 170 = 85
}

TEST_CASE("decode_group_texels places blocks row-major within z layers, at the padded extent", "[codec][decode]") {
  // 6×5×2 → padded 8×8×2: 2×2 blocks per layer; block (i, j, z) is constant with red 5-bit field n.
  const Extent3 e{6, 5, 2};
  std::vector<uint8_t> payload(*group_bytes(Format::PVTC, e));
  for (int n = 0; n < 8; ++n) {
    const uint16_t c = pack565(n + 1, 0, 0);
    payload[8 * n] = uint8_t(c);
    payload[8 * n + 1] = uint8_t(c >> 8);  // c1 = 0 < c0: 4-colour; codes 0: E0 everywhere
  }
  const auto t = decode_group_texels(Format::PVTC, e, payload, DecodeProfile::Ideal);
  REQUIRE(t.size() == 8u * 8 * 2);
  for (uint32_t z = 0; z < 2; ++z)
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 8; ++x) {
        const int n = int(z * 4 + (y / 4) * 2 + x / 4);
        REQUIRE(int(t[(z * 8 + y) * 8 + x].r) == expand5(n + 1));
      }
  const std::vector<uint8_t> raw{1, 2, 3};
  const auto r = decode_group_texels(Format::Raw, {3, 1, 1}, raw, DecodeProfile::Ideal);
  CHECK((r[2] == Rgba8{3, 0, 0, 255}));
  CHECK_THROWS_AS(decode_group_texels(Format::EPVTC, e, payload, DecodeProfile::Ideal), std::invalid_argument);
}
