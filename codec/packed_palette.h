// BC1 palettes packed for the fast decoders: for every profile, mode and endpoint-field pair, one 32-bit
// word holding the channel's four palette entries (entry i in bits 8i..8i+7). Built from
// channel_entries_lut (palette.h), so the fast decoders read the very arithmetic bc1_palette() uses.
#pragma once

#include <cstdint>

#include "codec/profile.h"

namespace pvtc {

struct PackedPalettes {
  uint32_t rb[2][32 * 32];  // [four-colour][v0 * 32 + v1], R and B (5-bit fields)
  uint32_t g[2][64 * 64];   // [four-colour][v0 * 64 + v1], G (6-bit fields)
};

// The tables of profile p, built on first use (thread-safe), about 40 KiB each.
const PackedPalettes& packed_palettes(DecodeProfile p);

// The packed R, G, B palettes of a colour block whose first 4 bytes (c0, c1 little-endian) are `c01`.
// 4-colour mode if `dxt3` or c0 > c1, else {E0, E1, midpoint, black}.
inline void block_palettes(const PackedPalettes& t, uint32_t c01, bool dxt3, uint32_t pal[3]) {
  const uint32_t c0 = c01 & 0xFFFF, c1 = c01 >> 16;
  const int four = (dxt3 || c0 > c1) ? 1 : 0;
  pal[0] = t.rb[four][((c0 >> 11) << 5) | (c1 >> 11)];
  pal[1] = t.g[four][(((c0 >> 5) & 63) << 6) | ((c1 >> 5) & 63)];
  pal[2] = t.rb[four][((c0 & 31) << 5) | (c1 & 31)];
}

}  // namespace pvtc
