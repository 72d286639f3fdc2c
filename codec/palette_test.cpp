#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "codec/palette.h"

using namespace pvtc;

namespace {
// A colour word whose three channels carry the raw fields a (6-bit, for G) and a & 31 (for R and B), so a
// loop over a, b in 0..63 visits every 6-bit pair in G and every 5-bit pair in R and B.
uint16_t word(int v) { return pack565(v & 31, v, v & 31); }
}  // namespace

TEST_CASE("published palette values for endpoints 0 and 255 (SPEC §3)", "[codec][palette]") {
  // 5-bit 31 and 6-bit 63 both expand to 255.
  auto e = channel_entries(DecodeProfile::Ideal, 0, 31, 5);
  CHECK(int(e.p2) == 85);
  CHECK(int(e.p3) == 170);
  e = channel_entries(DecodeProfile::Llvmpipe, 0, 63, 6);
  CHECK(int(e.p2) == 84);
  CHECK(int(e.p3) == 169);
  e = channel_entries(DecodeProfile::Nvidia, 0, 63, 6);
  CHECK(int(e.p2) == 80);
  CHECK(int(e.p3) == 175);
  e = channel_entries(DecodeProfile::Nvidia, 0, 31, 5);  // R/B from raw fields: 682/8, 1364/8
  CHECK(int(e.p2) == 85);
  CHECK(int(e.p3) == 170);
  e = channel_entries(DecodeProfile::Amd, 0, 31, 5);  // (21·255 + 32) >> 6, (43·255 + 32) >> 6
  CHECK(int(e.p2) == 84);
  CHECK(int(e.p3) == 171);
  e = channel_entries(DecodeProfile::Intel, 0, 31, 5);  // (85·255 + 128) >> 8, (171·255 + 128) >> 8
  CHECK(int(e.p2) == 85);
  CHECK(int(e.p3) == 170);
}

TEST_CASE("endpoint expansion is bit replication", "[codec][palette]") {
  CHECK(expand5(0) == 0);
  CHECK(expand5(31) == 255);
  CHECK(expand5(16) == 132);
  CHECK(expand6(63) == 255);
  CHECK(expand6(32) == 130);
  // replication is within one of v·255/(2^n − 1), not always its nearest integer (3 → 24, not 25)
  CHECK(expand5(3) == 24);
  CHECK(expand6(48) == 195);
  for (int v = 0; v < 32; ++v) CHECK(std::abs(expand5(v) - v * 255.0 / 31.0) < 1.0);
  for (int v = 0; v < 64; ++v) CHECK(std::abs(expand6(v) - v * 255.0 / 63.0) < 1.0);
}

TEST_CASE("every profile, every 5- and 6-bit endpoint pair: invariants", "[codec][palette]") {
  for (const auto& info : kProfiles) {
    INFO("profile " << info.name);
    int failures = 0;
    for (int a = 0; a < 64; ++a)
      for (int b = 0; b < 64; ++b) {
        const uint16_t c0 = word(a), c1 = word(b);
        for (bool dxt3 : {false, true}) {
          const auto pal = bc1_palette(c0, c1, info.profile, dxt3);
          const auto ideal = bc1_palette(c0, c1, DecodeProfile::Ideal, dxt3);
          const bool four = dxt3 || c0 > c1;
          const int e0[3] = {expand5(a & 31), expand6(a), expand5(a & 31)};
          const int e1[3] = {expand5(b & 31), expand6(b), expand5(b & 31)};
          for (int i = 0; i < 4; ++i) failures += pal[i].a != 255;
          for (int c = 0; c < 3; ++c) {
            auto ch = [c](const Rgba8& t) { return c == 0 ? t.r : c == 1 ? t.g : t.b; };
            failures += ch(pal[0]) != e0[c] || ch(pal[1]) != e1[c];  // E0/E1 exact
            for (int i = 2; i < 4; ++i)
              if (four || i == 2) failures += !within_d3d11_bound(ch(pal[i]), ch(ideal[i]), e0[c], e1[c]);
            if (!four) failures += ch(pal[3]) != 0;  // 3-colour entry 3 is black
          }
        }
        // DXT3 colour is 4-colour whatever the order of c0 and c1
        if (c0 <= c1) {
          const auto p3 = bc1_palette(c0, c1, info.profile, true);
          const auto p1 = bc1_palette(c0, c1, info.profile, false);
          const auto e = channel_entries(info.profile, a, b, 6);
          failures += p3[2].g != e.p2 || p3[3].g != e.p3 || p1[2].g != e.mid;
        }
      }
    CHECK(failures == 0);
  }
}

// SPEC's "81 % of endpoint pairs" counts interpolated entries: 81.0 % of the P2 and P3 entries differ
// (92.9 % of pairs have at least one differing entry).
TEST_CASE("NVIDIA green differs from ideal in about 81% of entries by up to 6 LSB (SPEC §3)", "[codec][palette]") {
  int differ = 0, max_diff = 0;
  for (int a = 0; a < 64; ++a)
    for (int b = 0; b < 64; ++b) {
      auto n = channel_entries(DecodeProfile::Nvidia, a, b, 6);
      auto i = channel_entries(DecodeProfile::Ideal, a, b, 6);
      int d = std::max(std::abs(n.p2 - i.p2), std::abs(n.p3 - i.p3));
      differ += (n.p2 != i.p2) + (n.p3 != i.p3);
      max_diff = std::max(max_diff, d);
    }
  CHECK(differ / 8192.0 == Approx(0.81).margin(0.005));
  CHECK(max_diff == 6);
}

TEST_CASE("the lookup table equals the formulas", "[codec][palette]") {
  for (const auto& info : kProfiles)
    for (int bits : {5, 6})
      for (int a = 0; a < (1 << bits); ++a)
        for (int b = 0; b < (1 << bits); ++b) {
          auto x = channel_entries(info.profile, a, b, bits);
          auto& y = channel_entries_lut(info.profile, a, b, bits);
          REQUIRE((x.p2 == y.p2 && x.p3 == y.p3 && x.mid == y.mid));
        }
}

TEST_CASE("D3D11 bound: strict, scaled by the endpoint distance, exact at 0 and 255", "[codec][palette]") {
  CHECK(within_d3d11_bound(100, 100, 0, 0));
  CHECK_FALSE(within_d3d11_bound(101, 100, 0, 0));
  CHECK(within_d3d11_bound(101, 100, 0, 1));
  CHECK(within_d3d11_bound(105, 100, 0, 134));        // 5 < 1 + 4.02
  CHECK_FALSE(within_d3d11_bound(105, 100, 0, 133));  // 5 < 1 + 3.99 fails
  CHECK_FALSE(within_d3d11_bound(1, 0, 0, 255));
  CHECK_FALSE(within_d3d11_bound(254, 255, 0, 255));
}
