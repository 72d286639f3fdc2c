// Channel ranges from palettes and codes (block_range.h) and the decode of a run of blocks
// (decode_channel_blocks): both held to the plain decoder, every profile and block kind.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "codec/block_decode.h"
#include "codec/block_range.h"
#include "codec/fast_decode.h"
#include "codec/group_codec.h"
#include "util/endian.h"

using namespace pvtc;

namespace {
// Random blocks of the kinds the decoders treat differently: 4-colour, 3-colour, constant, 3-colour with
// black codes, random bytes.
void random_block(int kind, bool bc2, std::mt19937& rng, uint8_t* b) {
  for (uint32_t i = 0; i < (bc2 ? 16u : 8u); ++i) b[i] = uint8_t(rng());
  uint8_t* colour = bc2 ? b + 8 : b;
  uint16_t c0 = uint16_t(rng()), c1 = uint16_t(rng());
  if (kind == 0) return;
  if (kind == 3) c1 = c0;
  if (kind != 3 && c0 == c1) c1 ^= 1;
  if ((kind == 1 && c0 < c1) || ((kind == 2 || kind == 4) && c0 > c1)) std::swap(c0, c1);
  if (kind == 4) store_le32(colour + 4, uint32_t(rng()) | 0xC3C3C3C3u);
  store_le16(colour, c0);
  store_le16(colour + 2, c1);
}
}  // namespace

TEST_CASE("a block's channel range over a texel subset is the min and max of its decoded texels", "[codec][decode]") {
  std::mt19937 rng(7);
  const uint32_t subsets[] = {kBlockAll, kBlockCol0, kBlockRow0, kBlockTexel0, 0x00000404u /* texels 1, 5 */};
  for (const auto& prof : kProfiles) {
    const PackedPalettes& t = packed_palettes(prof.profile);
    for (Format f : {Format::PVTC, Format::EPVTC})
      for (int n = 0; n < 4000; ++n) {
        uint8_t b[16];
        random_block(n % 5, f == Format::EPVTC, rng, b);
        Rgba8 tex[16];
        f == Format::EPVTC ? decode_bc2_block(b, prof.profile, tex) : decode_bc1_block(b, prof.profile, tex);
        for (uint32_t ch = 0; ch < 3; ++ch) {
          const BlockChannel bc = BlockChannel::of(t, f, b, ch);
          for (uint32_t subset : subsets) {
            ChannelRange want;
            for (uint32_t i = 0; i < 16; ++i)
              if (subset & (1u << (2 * i))) {
                const uint8_t v = ch == 0 ? tex[i].r : ch == 1 ? tex[i].g : tex[i].b;
                want.lo = std::min(want.lo, v);
                want.hi = std::max(want.hi, v);
              }
            const ChannelRange got = bc.range(subset);
            INFO(prof.name << " " << to_string(f) << " kind " << n % 5 << " channel " << ch << " subset " << subset);
            REQUIRE(got.lo == want.lo);
            REQUIRE(got.hi == want.hi);
          }
          const auto four = bc.ranges4();
          const uint32_t order[4] = {kBlockAll, kBlockCol0, kBlockRow0, kBlockTexel0};
          for (int q = 0; q < 4; ++q) {
            REQUIRE(four[q].lo == bc.range(order[q]).lo);
            REQUIRE(four[q].hi == bc.range(order[q]).hi);
          }
        }
      }
  }
}

TEST_CASE("decoding a run of blocks writes those blocks' texels of decode_group_channel and nothing else",
          "[codec][decode]") {
  std::mt19937 rng(11);
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (const Extent3 e : {Extent3{37, 22, 3}, Extent3{64, 8, 2}}) {
      const uint32_t bb = format_info(f).block_bytes, n = f == Format::EPVTC ? 2 : 1;
      std::vector<uint8_t> payload(*group_bytes(f, e));
      for (size_t b = 0; b < payload.size() / bb; ++b)
        random_block(int(rng() % 5), f == Format::EPVTC, rng, &payload[b * bb]);
      const Extent3 pe = padded_extent(f, e);
      const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
      for (const auto& prof : kProfiles) {
        std::vector<uint8_t> want(pe.voxels() * n);
        decode_group_channel(f, e, payload, prof.profile, 1, want, DecodeKernel::Plain);
        for (DecodeKernel k : available_kernels()) {
          const uint64_t row = rng() % (uint64_t(by) * e.z);
          const uint32_t i0 = rng() % bx, i1 = i0 + 1 + rng() % (bx - i0);
          std::vector<uint8_t> got(want.size(), 0xAB);
          decode_channel_blocks(k, f, e, payload.data(), prof.profile, 1, got.data(), row, i0, i1);
          const uint32_t z = uint32_t(row / by), j = uint32_t(row % by);
          size_t written = 0;
          for (uint32_t y = 0; y < pe.y; ++y)
            for (uint32_t x = 0; x < pe.x; ++x)
              for (uint32_t c = 0; c < n; ++c)
                for (uint32_t zz = 0; zz < pe.z; ++zz) {
                  const size_t at = pe.index(x, y, zz) * n + c;
                  const bool in = zz == z && y / 4 == j && x / 4 >= i0 && x / 4 < i1;
                  INFO(to_string(f) << " " << prof.name << " " << to_string(k) << " row " << row << " blocks " << i0
                                    << ".." << i1);
                  REQUIRE(got[at] == (in ? want[at] : uint8_t(0xAB)));
                  written += in;
                }
          CHECK(written == size_t(i1 - i0) * 16 * n);
        }
      }
      std::vector<uint8_t> out(pe.voxels() * n);
      CHECK_THROWS_AS(decode_channel_blocks(DecodeKernel::Table, f, e, payload.data(), DecodeProfile::Ideal, 0,
                                            out.data(), 0, 0, bx + 1),
                      std::invalid_argument);
    }
}
