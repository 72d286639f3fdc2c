#include <catch2/catch.hpp>

#include <random>

#include "codec/block_decode.h"
#include "codec/block_encode.h"
#include "codec/ccc.h"
#include "codec/palette.h"
#include "util/endian.h"

using namespace pvtc;

namespace {
const Quality kQualities[] = {Quality::Fast, Quality::High, Quality::Max};

BlockTexels from_rgba(const Rgba8 t[16]) {
  BlockTexels b;
  for (int i = 0; i < 16; ++i) b[i] = {t[i].r, t[i].g, t[i].b};
  return b;
}

// Squared error of a decoded block against texels (E-PVTC: CCC applied).
uint64_t decoded_error(const BlockTexels& want, const uint8_t* block, bool bc2, DecodeProfile p, CccFormula f) {
  Rgba8 t[16];
  bc2 ? decode_bc2_block(block, p, t) : decode_bc1_block(block, p, t);
  uint64_t e = 0;
  for (int i = 0; i < 16; ++i) {
    const uint8_t ch[3] = {t[i].r, t[i].g, t[i].b};
    for (int c = 0; c < 3; ++c) {
      const int v = bc2 ? ccc_correct8(f, ch[c], t[i].a / 17) : ch[c];
      e += uint64_t((v - want[i][c]) * (v - want[i][c]));
    }
  }
  return e;
}
}  // namespace

// Not every 8-bit value is a palette entry of some 5-bit pair (ideal: 120 of 256 are not), so a constant
// block is exact where its colour is representable: here an expanded 565 colour.
TEST_CASE("a constant block decodes exactly: every profile, both formats, every quality", "[codec][encode]") {
  std::mt19937 rng(1);
  for (const auto& prof : kProfiles)
    for (Quality q : kQualities)
      for (int n = 0; n < 200; ++n) {
        BlockTexels t;
        const uint16_t w = n == 0 ? 0 : n == 1 ? 0xffff : uint16_t(rng());
        t.fill({uint8_t(expand5(r5_of(w))), uint8_t(expand6(g6_of(w))), uint8_t(expand5(b5_of(w)))});
        BlockEncodeParams p;
        p.profile = prof.profile;
        p.quality = q;
        uint8_t b1[8], b2[16];
        INFO("profile " << prof.name << " quality " << to_string(q) << " value " << int(t[0][0]) << "," << int(t[0][1])
                        << "," << int(t[0][2]));
        CHECK(encode_pvtc_block(t, p, b1) == 0);
        CHECK(decoded_error(t, b1, false, prof.profile, p.ccc) == 0);
        CHECK(encode_epvtc_block(t, p, b2) == 0);
        CHECK(decoded_error(t, b2, true, prof.profile, p.ccc) == 0);
        CHECK(load_le16(b2 + 8) > load_le16(b2 + 10));
      }
}

TEST_CASE("a block of palette entries of the targeted profile decodes exactly", "[codec][encode]") {
  std::mt19937 rng(2);
  for (const auto& prof : kProfiles)
    for (Quality q : kQualities)
      for (int n = 0; n < 300; ++n) {
        uint16_t c0 = uint16_t(rng()), c1 = uint16_t(rng());
        if (c0 == c1) continue;
        const bool three = n % 3 == 0;  // PVTC only: a 3-colour block (its midpoint, no black)
        if ((c0 > c1) == three) std::swap(c0, c1);
        uint8_t src[8];
        store_le16(src, c0);
        store_le16(src + 2, c1);
        uint32_t codes = 0;
        for (int i = 0; i < 16; ++i) {
          uint32_t k = i < 2 ? uint32_t(i) : rng() % (three ? 3 : 4);  // both endpoints appear
          codes |= k << (2 * i);
        }
        store_le32(src + 4, codes);
        Rgba8 tex[16];
        decode_bc1_block(src, prof.profile, tex);
        const BlockTexels t = from_rgba(tex);
        BlockEncodeParams p;
        p.profile = prof.profile;
        p.quality = q;
        INFO("profile " << prof.name << " quality " << to_string(q) << " c0 " << c0 << " c1 " << c1);
        uint8_t b1[8], b2[16];
        CHECK(encode_pvtc_block(t, p, b1) == 0);
        CHECK(decoded_error(t, b1, false, prof.profile, p.ccc) == 0);
        if (!three) {
          CHECK(encode_epvtc_block(t, p, b2) == 0);
          CHECK(decoded_error(t, b2, true, prof.profile, p.ccc) == 0);
        }
      }
}

TEST_CASE("encoders report the error their block decodes to, under the targeted profile", "[codec][encode]") {
  std::mt19937 rng(3);
  for (const auto& prof : kProfiles)
    for (Quality q : kQualities)
      for (CccFormula f : {CccFormula::Exact, CccFormula::Thesis})
        for (int n = 0; n < 40; ++n) {
          BlockTexels t;
          for (auto& px : t)
            for (auto& c : px) c = uint8_t(rng() % 256);
          BlockEncodeParams p;
          p.profile = prof.profile;
          p.quality = q;
          p.ccc = f;
          uint8_t b1[8], b2[16];
          const uint64_t e1 = encode_pvtc_block(t, p, b1), e2 = encode_epvtc_block(t, p, b2);
          CHECK(e1 == decoded_error(t, b1, false, prof.profile, f));
          CHECK(e2 == decoded_error(t, b2, true, prof.profile, f));
          CHECK(load_le16(b2 + 8) > load_le16(b2 + 10));  // DXT3 written with c0 > c1 (SPEC §2)
        }
}

TEST_CASE("E-PVTC is never worse than its colour alone, and higher quality is never worse", "[codec][encode]") {
  std::mt19937 rng(4);
  for (int n = 0; n < 300; ++n) {
    BlockTexels t;
    const int base = int(rng() % 200), amp = int(rng() % 60);
    for (auto& px : t)
      for (auto& c : px) c = uint8_t(base + int(rng() % uint32_t(amp + 1)));
    BlockEncodeParams p;
    p.profile = DecodeProfile::Llvmpipe;
    uint64_t e[3], e3[3];
    for (Quality q : kQualities) {
      p.quality = q;
      uint8_t b2[16], b1[8];
      e[int(q)] = encode_pvtc_block(t, p, b1);
      e3[int(q)] = encode_epvtc_block(t, p, b2);
      uint8_t plain[16];
      std::copy(b2, b2 + 16, plain);
      for (int i = 0; i < 8; ++i) plain[i] = 0x77;  // k = 7: no correction
      CHECK(e3[int(q)] <= decoded_error(t, plain, true, p.profile, p.ccc));
    }
    CHECK(e[2] <= e[1]);
    CHECK(e3[2] <= e3[1]);
  }
}

TEST_CASE("encoding for a profile is better on that profile than encoding for ideal", "[codec][encode]") {
  std::mt19937 rng(5);
  for (DecodeProfile target : {DecodeProfile::Llvmpipe, DecodeProfile::Nvidia, DecodeProfile::Amd}) {
    uint64_t aimed = 0, ideal = 0;
    for (int n = 0; n < 400; ++n) {
      BlockTexels t;
      const int base = int(rng() % 180), amp = int(rng() % 70);
      for (auto& px : t)
        for (auto& c : px) c = uint8_t(base + int(rng() % uint32_t(amp + 1)));
      BlockEncodeParams p;
      uint8_t a[8], b[8];
      p.profile = target;
      encode_pvtc_block(t, p, a);
      p.profile = DecodeProfile::Ideal;
      encode_pvtc_block(t, p, b);
      aimed += decoded_error(t, a, false, target, p.ccc);
      ideal += decoded_error(t, b, false, target, p.ccc);
    }
    INFO("profile " << to_string(target));
    CHECK(aimed < ideal);
  }
}

// Constant PVTC blocks are solved in closed form (block_encode.cpp, constant_block): no pair of endpoint
// words near the colour, in either mode, may give a lower error with one code for all texels.
TEST_CASE("a constant PVTC block is optimal among the words near its colour", "[codec][encode]") {
  std::mt19937 rng(6);
  for (const auto& prof : kProfiles)
    for (int n = 0; n < 8; ++n) {
      const int v[3] = {int(rng() % 256), int(rng() % 256), int(rng() % 256)};
      BlockTexels t;
      for (auto& px : t) px = {uint8_t(v[0]), uint8_t(v[1]), uint8_t(v[2])};
      BlockEncodeParams p;
      p.profile = prof.profile;
      p.quality = Quality::High;
      uint8_t b[8];
      const uint64_t got = encode_pvtc_block(t, p, b);
      CHECK(got == decoded_error(t, b, false, prof.profile, p.ccc));
      // fields within ±2 of v/8 (R, B) and v/4 (G) for both words: 5^6 pairs
      const int centre[3] = {v[0] >> 3, v[1] >> 2, v[2] >> 3}, fmax[3] = {31, 63, 31};
      uint64_t best = UINT64_MAX;
      int f[6];
      for (int x = 0; x < 15625; ++x) {
        bool ok = true;
        for (int k = 0, y = x; k < 6; ++k, y /= 5) {
          f[k] = centre[k % 3] - 2 + y % 5;
          ok = ok && f[k] >= 0 && f[k] <= fmax[k % 3];
        }
        if (!ok) continue;
        const auto pal = bc1_palette(pack565(f[0], f[1], f[2]), pack565(f[3], f[4], f[5]), prof.profile, false);
        for (const Rgba8& e : pal) {
          const int d[3] = {e.r - v[0], e.g - v[1], e.b - v[2]};
          best = std::min(best, 16 * uint64_t(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
        }
      }
      INFO("profile " << prof.name << " colour " << v[0] << "," << v[1] << "," << v[2]);
      CHECK(got <= best);
    }
}
