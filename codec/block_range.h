// The range of one channel's values over a subset of a BC1/BC2 block's texels, read from the block's
// palette and its 2-bit codes without decoding a texel: exactly the minimum and maximum of the values the
// decoders (decode_bc1_block, decode_channel_rows) write there, under the profile the palettes are for.
// The reference renderer's empty-space tables are built from these (reference/empty_space.h).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "codec/format.h"
#include "codec/packed_palette.h"
#include "util/endian.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pvtc {

// Texel subsets as masks over the 32-bit code word (bit 2i for texel i = 4·row + col).
inline constexpr uint32_t kBlockAll = 0x55555555u;   // every texel
inline constexpr uint32_t kBlockCol0 = 0x01010101u;  // column 0 (texels 0, 4, 8, 12)
inline constexpr uint32_t kBlockRow0 = 0x00000055u;  // row 0 (texels 0..3)
inline constexpr uint32_t kBlockTexel0 = 0x00000001u;

struct ChannelRange {
  uint8_t lo = 255, hi = 0;  // lo > hi: the subset is empty
};

// One channel of a colour block: its four palette entries (entry i in bits 8i..8i+7) and its code word.
struct BlockChannel {
  uint32_t palette = 0, codes = 0;

  // The block at `block` (8 bytes BC1, 16 bytes BC2: colour in bytes 8..15, always 4-colour mode).
  static BlockChannel of(const PackedPalettes& t, Format f, const uint8_t* block, uint32_t channel) {
    const bool bc2 = f == Format::EPVTC;
    const uint8_t* colour = bc2 ? block + 8 : block;
    const uint32_t c01 = load_le32(colour), c0 = c01 & 0xFFFF, c1 = c01 >> 16;
    const int four = (bc2 || c0 > c1) ? 1 : 0;  // block_palettes(), one channel
    const uint32_t pal = channel == 0   ? t.rb[four][((c0 >> 11) << 5) | (c1 >> 11)]
                         : channel == 1 ? t.g[four][(((c0 >> 5) & 63) << 6) | ((c1 >> 5) & 63)]
                                        : t.rb[four][((c0 & 31) << 5) | (c1 & 31)];
    return {pal, load_le32(colour + 4)};
  }

  // Min and max over the texels of `subset` (a mask of the k*-constants above, or any union of bits 2i).
  ChannelRange range(uint32_t subset) const {
    const uint32_t lo = codes & 0x55555555u, hi = (codes >> 1) & 0x55555555u;
    const uint32_t used[4] = {~(lo | hi) & subset, lo & ~hi & subset, hi & ~lo & subset, lo & hi & subset};
    ChannelRange r;
    for (uint32_t c = 0; c < 4; ++c) {  // without branches: which codes occur is data, not predictable
      const uint8_t v = uint8_t(palette >> (8 * c)), m = uint8_t(0u - uint32_t(used[c] != 0));
      r.lo = std::min(r.lo, uint8_t(v | ~m));
      r.hi = std::max(r.hi, uint8_t(v & m));
    }
    return r;
  }

  // range(kBlockAll), range(kBlockCol0), range(kBlockRow0), range(kBlockTexel0) at once (the empty-space
  // tables' four subsets; SSE2 where the CPU has it).
  std::array<ChannelRange, 4> ranges4() const {
#if defined(__SSE2__)
    // Lane s (32 bits) of `used[c]`: whether code c occurs in subset s; packed to bytes 4s + c.
    const uint32_t lo = codes & 0x55555555u, hi = (codes >> 1) & 0x55555555u;
    const __m128i subsets = _mm_setr_epi32(int(kBlockAll), int(kBlockCol0), int(kBlockRow0), int(kBlockTexel0));
    const __m128i zero = _mm_setzero_si128();
    __m128i occurs[4];
    const uint32_t planes[4] = {~(lo | hi) & kBlockAll, lo & ~hi, hi & ~lo, lo & hi};
    for (int c = 0; c < 4; ++c)  // all ones where code c occurs in the lane's subset
      occurs[c] = _mm_xor_si128(_mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int(planes[c])), subsets), zero),
                                _mm_set1_epi32(-1));
    // Transpose to bytes: byte 4s + c of m = occurs[c] lane s.
    const __m128i m01 =
        _mm_packs_epi32(_mm_unpacklo_epi32(occurs[0], occurs[1]), _mm_unpackhi_epi32(occurs[0], occurs[1]));
    const __m128i m23 =
        _mm_packs_epi32(_mm_unpacklo_epi32(occurs[2], occurs[3]), _mm_unpackhi_epi32(occurs[2], occurs[3]));
    // m01: 16-bit (s0c0 s0c1 s1c0 s1c1 s2c0 s2c1 s3c0 s3c1), m23 likewise for codes 2, 3.
    const __m128i m = _mm_packs_epi16(_mm_unpacklo_epi32(m01, m23), _mm_unpackhi_epi32(m01, m23));
    // m bytes: s0c0 s0c1 s0c2 s0c3 s1c0 ... : each 32-bit lane is one subset, byte c its code c.
    const __m128i v = _mm_set1_epi32(int(palette));
    __m128i mn = _mm_or_si128(v, _mm_xor_si128(m, _mm_set1_epi32(-1))), mx = _mm_and_si128(v, m);
    mn = _mm_min_epu8(mn, _mm_srli_epi32(mn, 16));
    mn = _mm_min_epu8(mn, _mm_srli_epi32(mn, 8));
    mx = _mm_max_epu8(mx, _mm_srli_epi32(mx, 16));
    mx = _mm_max_epu8(mx, _mm_srli_epi32(mx, 8));
    alignas(16) uint32_t l[4], h[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(l), mn);
    _mm_store_si128(reinterpret_cast<__m128i*>(h), mx);
    return {ChannelRange{uint8_t(l[0]), uint8_t(h[0])}, ChannelRange{uint8_t(l[1]), uint8_t(h[1])},
            ChannelRange{uint8_t(l[2]), uint8_t(h[2])}, ChannelRange{uint8_t(l[3]), uint8_t(h[3])}};
#else
    return {range(kBlockAll), range(kBlockCol0), range(kBlockRow0), range(kBlockTexel0)};
#endif
  }
};

}  // namespace pvtc
