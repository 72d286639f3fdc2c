// The range of one channel's values over a subset of a BC1/BC2 block's texels, read from the block's
// palette and its 2-bit codes without decoding a texel: exactly the minimum and maximum of the values the
// decoders (decode_bc1_block, decode_channel_rows) write there, under the profile the palettes are for.
// The reference renderer's empty-space tables are built from these (reference/empty_space.h).
#pragma once

#include <algorithm>
#include <cstdint>

#include "codec/format.h"
#include "codec/packed_palette.h"
#include "util/endian.h"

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
    uint32_t pal[3];
    block_palettes(t, load_le32(colour), bc2, pal);
    return {pal[channel], load_le32(colour + 4)};
  }

  // Min and max over the texels of `subset` (a mask of the k*-constants above, or any union of bits 2i).
  ChannelRange range(uint32_t subset) const {
    const uint32_t lo = codes & 0x55555555u, hi = (codes >> 1) & 0x55555555u;
    const uint32_t used[4] = {~(lo | hi) & subset, lo & ~hi & subset, hi & ~lo & subset, lo & hi & subset};
    ChannelRange r;
    for (uint32_t c = 0; c < 4; ++c)
      if (used[c]) {
        const uint8_t v = uint8_t(palette >> (8 * c));
        r.lo = std::min(r.lo, v);
        r.hi = std::max(r.hi, v);
      }
    return r;
  }
};

}  // namespace pvtc
