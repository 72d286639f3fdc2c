#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <vector>

#include "codec/block_decode.h"
#include "codec/ccc.h"
#include "codec/fast_decode.h"
#include "codec/group_codec.h"
#include "codec/packed_palette.h"
#include "codec/palette.h"
#include "util/endian.h"

using namespace pvtc;

namespace {
// The block kinds the decoders treat differently, each with random codes, plus fully random bytes.
enum class Kind { Random, FourColour, ThreeColour, Constant, ThreeColourBlack, Extreme };
constexpr Kind kKinds[] = {Kind::Random,   Kind::FourColour,       Kind::ThreeColour,
                           Kind::Constant, Kind::ThreeColourBlack, Kind::Extreme};

void make_block(Kind kind, bool bc2, std::mt19937& rng, uint8_t* b) {
  for (uint32_t i = 0; i < (bc2 ? 16u : 8u); ++i) b[i] = uint8_t(rng());
  uint8_t* colour = bc2 ? b + 8 : b;
  uint16_t c0 = uint16_t(rng()), c1 = uint16_t(rng());
  switch (kind) {
    case Kind::Random:
      return;
    case Kind::FourColour:
      if (c0 == c1) c1 ^= 1;
      if (c0 < c1) std::swap(c0, c1);
      break;
    case Kind::ThreeColour:
      if (c0 == c1) c1 ^= 1;
      if (c0 > c1) std::swap(c0, c1);
      break;
    case Kind::Constant:
      c1 = c0;
      break;
    case Kind::ThreeColourBlack:  // c0 < c1, every texel's code 3 (black in BC1) or a mix of 3 and others
      if (c0 == c1) c1 ^= 1;
      if (c0 > c1) std::swap(c0, c1);
      store_le32(colour + 4, rng() % 2 ? 0xFFFFFFFFu : (uint32_t(rng()) | 0xC3C3C3C3u));
      break;
    case Kind::Extreme: {  // endpoint and alpha extremes: 0x0000/0xFFFF, codes 0 and 15 (largest corrections)
      const uint16_t e[] = {0x0000, 0xFFFF, 0x001F, 0xF800, 0x07E0};
      c0 = e[rng() % 5], c1 = e[rng() % 5];
      if (bc2) store_le64(b, rng() % 2 ? 0 : ~uint64_t(0));
      break;
    }
  }
  store_le16(colour, c0);
  store_le16(colour + 2, c1);
}

std::vector<uint8_t> make_payload(Format f, Extent3 e, uint32_t seed) {
  std::mt19937 rng(seed);
  const uint32_t bb = format_info(f).block_bytes;
  std::vector<uint8_t> p(*group_bytes(f, e));
  for (size_t b = 0; b < p.size() / bb; ++b)
    make_block(kKinds[rng() % std::size(kKinds)], f == Format::EPVTC, rng, &p[b * bb]);
  return p;
}

// Extents with whole and partial blocks and strips (four blocks side by side) in x and y.
constexpr Extent3 kExtents[] = {{16, 4, 1}, {37, 22, 3}, {64, 16, 2}, {5, 3, 2}, {33, 8, 1}, {48, 13, 1}};
}  // namespace

TEST_CASE("packed palettes are bc1_palette's entries for every profile, mode and endpoint pair", "[codec][decode]") {
  std::mt19937 rng(3);
  for (const auto& prof : kProfiles) {
    const PackedPalettes& t = packed_palettes(prof.profile);
    for (int n = 0; n < 6000; ++n) {
      const uint16_t c0 = uint16_t(rng()), c1 = n % 7 == 0 ? c0 : uint16_t(rng());
      for (bool dxt3 : {false, true}) {
        uint32_t pal[3];
        block_palettes(t, uint32_t(c0) | (uint32_t(c1) << 16), dxt3, pal);
        const auto want = bc1_palette(c0, c1, prof.profile, dxt3);
        std::array<Rgba8, 4> got;
        for (int i = 0; i < 4; ++i)
          got[i] = {uint8_t(pal[0] >> (8 * i)), uint8_t(pal[1] >> (8 * i)), uint8_t(pal[2] >> (8 * i)), 255};
        INFO(prof.name << " c0 " << c0 << " c1 " << c1 << " dxt3 " << dxt3);
        REQUIRE(got == want);
      }
    }
  }
}

TEST_CASE("every decode kernel equals the plain decoder on every profile, block kind and CCC", "[codec][decode]") {
  const auto kernels = available_kernels();
  REQUIRE(kernels.front() == DecodeKernel::Plain);
  INFO("kernels available: " << kernels.size());
  uint32_t seed = 1;
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (const Extent3& e : kExtents) {
      const auto payload = make_payload(f, e, seed++);
      for (const auto& prof : kProfiles)
        for (int mode = 0; mode < (f == Format::EPVTC ? 3 : 1); ++mode) {
          DecodeOptions opt;
          opt.profile = prof.profile;
          opt.apply_ccc = mode != 0;
          opt.ccc = mode == 2 ? CccFormula::Thesis : CccFormula::Exact;
          std::vector<std::vector<uint8_t>> want(3, std::vector<uint8_t>(e.voxels()));
          std::vector<std::span<uint8_t>> ws(want.begin(), want.end());
          decode_group_into(f, e, payload, opt, ws, DecodeKernel::Plain);
          const auto want_rgba = decode_group_texels(f, e, payload, prof.profile, DecodeKernel::Plain);
          for (DecodeKernel k : kernels) {
            INFO(to_string(f) << " " << e.to_string() << " " << prof.name << " ccc mode " << mode << " kernel "
                              << to_string(k));
            std::vector<std::vector<uint8_t>> got(3, std::vector<uint8_t>(e.voxels(), 0xAB));
            std::vector<std::span<uint8_t>> gs(got.begin(), got.end());
            decode_group_into(f, e, payload, opt, gs, k);
            REQUIRE(got == want);
            REQUIRE(decode_group_texels(f, e, payload, prof.profile, k) == want_rgba);
          }
        }
    }
}

TEST_CASE("one channel of the texels, every kernel, is decode_group_texels' channel and alpha", "[codec][decode]") {
  uint32_t seed = 50;
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (const Extent3& e : kExtents) {
      const auto payload = make_payload(f, e, seed++);
      const uint32_t n = f == Format::EPVTC ? 2 : 1;
      for (const auto& prof : kProfiles) {
        const auto rgba = decode_group_texels(f, e, payload, prof.profile, DecodeKernel::Plain);
        for (uint32_t ch = 0; ch < 3; ++ch) {
          std::vector<uint8_t> want(rgba.size() * n);
          for (size_t i = 0; i < rgba.size(); ++i) {
            want[i * n] = ch == 0 ? rgba[i].r : ch == 1 ? rgba[i].g : rgba[i].b;
            if (n == 2) want[i * n + 1] = rgba[i].a;
          }
          for (DecodeKernel k : available_kernels()) {
            INFO(to_string(f) << " " << e.to_string() << " " << prof.name << " channel " << ch << " kernel "
                              << to_string(k));
            std::vector<uint8_t> got(want.size(), 0xAB);
            decode_group_channel(f, e, payload, prof.profile, ch, got, k);
            REQUIRE(got == want);
          }
        }
      }
    }
  std::vector<uint8_t> out(16);
  const Extent3 e{4, 4, 1};
  CHECK_THROWS_AS(decode_group_channel(Format::PVTC, e, std::vector<uint8_t>(8), DecodeProfile::Ideal, 3, out),
                  std::invalid_argument);
  CHECK_THROWS_AS(decode_group_channel(Format::PVTC, e, std::vector<uint8_t>(8), DecodeProfile::Ideal, 0,
                                       std::span<uint8_t>(out).first(15)),
                  std::invalid_argument);
  CHECK_THROWS_AS(decode_group_channel(Format::PVTC, e, std::vector<uint8_t>(7), DecodeProfile::Ideal, 0, out),
                  std::invalid_argument);
}

TEST_CASE("the plain planar decoder is the block decoders plus the CCC of ccc.h", "[codec][decode]") {
  // The model the fast kernels are held to, itself held to decode_bc2_block and ccc_correct8 texel by texel.
  const Extent3 e{9, 6, 2};
  const auto payload = make_payload(Format::EPVTC, e, 99);
  for (CccFormula fo : {CccFormula::Exact, CccFormula::Thesis}) {
    DecodeOptions opt;
    opt.profile = DecodeProfile::Nvidia;
    opt.ccc = fo;
    const auto got = decode_group(Format::EPVTC, e, payload, opt);
    const uint32_t bx = blocks_x(Format::EPVTC, e), by = blocks_y(Format::EPVTC, e);
    for (uint32_t z = 0; z < e.z; ++z)
      for (uint32_t y = 0; y < e.y; ++y)
        for (uint32_t x = 0; x < e.x; ++x) {
          Rgba8 t[16];
          decode_bc2_block(&payload[((uint64_t(z) * by + y / 4) * bx + x / 4) * 16], opt.profile, t);
          const Rgba8 v = t[4 * (y % 4) + x % 4];
          const int k = v.a / 17;
          REQUIRE(got[0][e.index(x, y, z)] == ccc_correct8(fo, v.r, k));
          REQUIRE(got[1][e.index(x, y, z)] == ccc_correct8(fo, v.g, k));
          REQUIRE(got[2][e.index(x, y, z)] == ccc_correct8(fo, v.b, k));
        }
  }
}

TEST_CASE("decode kernels: names, and Best resolves to one this CPU runs", "[codec][decode]") {
  CHECK(kernel_available(resolve_kernel(DecodeKernel::Best)));
  CHECK(resolve_kernel(DecodeKernel::Best) != DecodeKernel::Best);
  for (DecodeKernel k : available_kernels()) CHECK(parse_decode_kernel(to_string(k)) == k);
  CHECK(!parse_decode_kernel("mmx"));
}

TEST_CASE("every decode kernel equals the plain decoder on payloads of one block kind each", "[codec][decode]") {
  // The random payloads above mix the kinds; here each kind fills a whole payload, so none can be missed.
  const Extent3 e{37, 22, 2};
  uint32_t seed = 200;
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (Kind kind : kKinds) {
      std::mt19937 rng(seed++);
      const uint32_t bb = format_info(f).block_bytes;
      std::vector<uint8_t> payload(*group_bytes(f, e));
      for (size_t b = 0; b < payload.size() / bb; ++b) make_block(kind, f == Format::EPVTC, rng, &payload[b * bb]);
      for (const auto& prof : kProfiles) {
        const auto want = decode_group_texels(f, e, payload, prof.profile, DecodeKernel::Plain);
        DecodeOptions opt;
        opt.profile = prof.profile;
        std::vector<std::vector<uint8_t>> planar(3, std::vector<uint8_t>(e.voxels()));
        std::vector<std::span<uint8_t>> ps(planar.begin(), planar.end());
        decode_group_into(f, e, payload, opt, ps, DecodeKernel::Plain);
        std::vector<uint8_t> channel(want.size() * (f == Format::EPVTC ? 2 : 1));
        decode_group_channel(f, e, payload, prof.profile, 2, channel, DecodeKernel::Plain);
        for (DecodeKernel k : available_kernels()) {
          INFO(to_string(f) << " kind " << int(kind) << " " << prof.name << " kernel " << to_string(k));
          REQUIRE(decode_group_texels(f, e, payload, prof.profile, k) == want);
          std::vector<std::vector<uint8_t>> got(3, std::vector<uint8_t>(e.voxels(), 0xAB));
          std::vector<std::span<uint8_t>> gs(got.begin(), got.end());
          decode_group_into(f, e, payload, opt, gs, k);
          REQUIRE(got == planar);
          std::vector<uint8_t> ch(channel.size(), 0xAB);
          decode_group_channel(f, e, payload, prof.profile, 2, ch, k);
          REQUIRE(ch == channel);
        }
      }
    }
}
