// BC1 palettes under each decode profile (SPEC §2, §3). This is the one definition of the profiles'
// arithmetic: the decoder, the encoders' error metric, the block debugger and the reference renderer all
// build their palettes here, so an encoder aimed at a profile optimises for exactly what that decoder shows.
#pragma once

#include <array>
#include <cstdint>

#include "codec/profile.h"
#include "codec/rgba8.h"

namespace pvtc {

// RGB565 fields of a BC1 endpoint word (R in bits 15..11, G in 10..5, B in 4..0).
inline int r5_of(uint16_t c) { return c >> 11; }
inline int g6_of(uint16_t c) { return (c >> 5) & 63; }
inline int b5_of(uint16_t c) { return c & 31; }
inline uint16_t pack565(int r5, int g6, int b5) { return uint16_t((r5 << 11) | (g6 << 5) | b5); }

// Endpoint expansion by bit replication, identical in every decoder (SPEC §2).
constexpr int expand5(int v5) { return (v5 << 3) | (v5 >> 2); }
constexpr int expand6(int v6) { return (v6 << 2) | (v6 >> 4); }
constexpr int expand_bits(int v, int bits) { return bits == 5 ? expand5(v) : expand6(v); }

// The interpolated entries of one channel: P2, P3 of 4-colour mode and the 3-colour midpoint.
struct ChannelEntries {
  uint8_t p2, p3, mid;
};

// One channel under profile p, from the raw fields v0, v1 of `bits` bits: 5 for R and B, 6 for G
// (the width also selects NVIDIA's rule: R/B from the raw fields, G from the expanded endpoints).
ChannelEntries channel_entries(DecodeProfile p, int v0, int v1, int bits);

// The same as a table lookup (built at compile time for every profile and pair); the hot path.
namespace detail {
struct EntryTables {
  ChannelEntries t5[kProfileCount][32 * 32];  // [profile][v0 * 32 + v1]
  ChannelEntries t6[kProfileCount][64 * 64];
};
extern const EntryTables kEntryTables;
}  // namespace detail
inline const ChannelEntries& channel_entries_lut(DecodeProfile p, int v0, int v1, int bits) {
  return bits == 5 ? detail::kEntryTables.t5[int(p)][v0 * 32 + v1] : detail::kEntryTables.t6[int(p)][v0 * 64 + v1];
}

// The 4 palette entries of one channel from its raw fields v0, v1: E0, E1, then P2, P3 in 4-colour mode
// (`four`) or the midpoint and black in 3-colour mode. Every palette of the tree is built from this one.
// (8-bit values as int: the encoder's inner loops use them as numbers, and byte packing costs there.)
inline std::array<int, 4> channel_palette(DecodeProfile p, int v0, int v1, int bits, bool four) {
  const ChannelEntries& e = channel_entries_lut(p, v0, v1, bits);
  return {expand_bits(v0, bits), expand_bits(v1, bits), four ? e.p2 : e.mid, four ? e.p3 : 0};
}

// The 4 palette entries (RGBA8, alpha 255) of a BC1 colour block. 4-colour mode if c0 > c1 or `dxt3`
// (BC2 colour is always 4-colour, SPEC §2); otherwise {E0, E1, midpoint, black}.
std::array<Rgba8, 4> bc1_palette(uint16_t c0, uint16_t c1, DecodeProfile p, bool dxt3);

// Direct3D 11 functional specification §19.5.2, one channel in 8-bit units (SPEC §3):
// |decoded - reference| < 1 + 0.03·|e0 - e1|, and a reference of exactly 0 or 255 must be met exactly.
// e0, e1 are the channel's expanded 8-bit endpoints.
bool within_d3d11_bound(int decoded, int reference, int e0, int e1);

}  // namespace pvtc
