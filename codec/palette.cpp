#include "codec/palette.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace pvtc {

namespace {

// Each profile of SPEC §3 is one function: raw fields and expanded endpoints of one channel in, the
// interpolated entries out. `/` truncates and `>>` floors, exactly as in the table.
constexpr ChannelEntries ideal(int, int, int e0, int e1, int) {
  return {uint8_t((2 * e0 + e1) / 3), uint8_t((e0 + 2 * e1) / 3), uint8_t((e0 + e1) / 2)};
}

constexpr ChannelEntries llvmpipe(int, int, int e0, int e1, int) {
  int d = e1 - e0;
  return {uint8_t(e0 + ((85 * d) >> 8)), uint8_t(e0 + ((170 * d) >> 8)), uint8_t((e0 + e1 + 1) >> 1)};
}

constexpr ChannelEntries nvidia(int v0, int v1, int e0, int e1, int bits) {
  if (bits == 5)  // R and B: from the raw 5-bit fields
    return {uint8_t(((2 * v0 + v1) * 22) / 8), uint8_t(((v0 + 2 * v1) * 22) / 8), uint8_t(((v0 + v1) * 33) / 8)};
  // G: from the expanded endpoints; P3 swaps the roles of E0 and E1
  auto lerp = [](int a, int b, int k) {
    int d = b - a;
    return uint8_t((256 * a + d / 4 + 128 + k * d) / 256);
  };
  return {lerp(e0, e1, 80), lerp(e1, e0, 80), lerp(e0, e1, 128)};
}

constexpr ChannelEntries amd(int, int, int e0, int e1, int) {
  return {uint8_t((43 * e0 + 21 * e1 + 32) >> 6), uint8_t((21 * e0 + 43 * e1 + 32) >> 6), uint8_t((e0 + e1 + 1) >> 1)};
}

constexpr ChannelEntries intel(int, int, int e0, int e1, int) {
  return {uint8_t((171 * e0 + 85 * e1 + 128) >> 8), uint8_t((85 * e0 + 171 * e1 + 128) >> 8),
          uint8_t((128 * e0 + 128 * e1 + 128) >> 8)};
}

using ProfileFn = ChannelEntries (*)(int v0, int v1, int e0, int e1, int bits);

constexpr ProfileFn profile_fn(DecodeProfile p) {
  switch (p) {
    case DecodeProfile::Ideal:
      return ideal;
    case DecodeProfile::Llvmpipe:
      return llvmpipe;
    case DecodeProfile::Nvidia:
      return nvidia;
    case DecodeProfile::Amd:
      return amd;
    case DecodeProfile::Intel:
      return intel;
  }
  throw std::invalid_argument("unknown decode profile code " + std::to_string(int(p)));
}

constexpr ChannelEntries entries(DecodeProfile p, int v0, int v1, int bits) {
  return profile_fn(p)(v0, v1, expand_bits(v0, bits), expand_bits(v1, bits), bits);
}

constexpr detail::EntryTables make_tables() {
  detail::EntryTables t{};
  for (int p = 0; p < int(kProfileCount); ++p) {
    for (int a = 0; a < 32; ++a)
      for (int b = 0; b < 32; ++b) t.t5[p][a * 32 + b] = entries(DecodeProfile(p), a, b, 5);
    for (int a = 0; a < 64; ++a)
      for (int b = 0; b < 64; ++b) t.t6[p][a * 64 + b] = entries(DecodeProfile(p), a, b, 6);
  }
  return t;
}

}  // namespace

// Constant-initialised (no static-initialisation order to worry about).
constexpr detail::EntryTables detail::kEntryTables = make_tables();

ChannelEntries channel_entries(DecodeProfile p, int v0, int v1, int bits) { return entries(p, v0, v1, bits); }

std::array<Rgba8, 4> bc1_palette(uint16_t c0, uint16_t c1, DecodeProfile p, bool dxt3) {
  const bool four = dxt3 || c0 > c1;
  const std::array<int, 4> r = channel_palette(p, r5_of(c0), r5_of(c1), 5, four);
  const std::array<int, 4> g = channel_palette(p, g6_of(c0), g6_of(c1), 6, four);
  const std::array<int, 4> b = channel_palette(p, b5_of(c0), b5_of(c1), 5, four);
  std::array<Rgba8, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = {uint8_t(r[i]), uint8_t(g[i]), uint8_t(b[i]), 255};
  return out;
}

bool within_d3d11_bound(int decoded, int reference, int e0, int e1) {
  if (reference == 0 || reference == 255) return decoded == reference;
  // |d - r| / 255 < 1/255 + 0.03 |e0 - e1| / 255  ⇔  100 |d - r| < 100 + 3 |e0 - e1| (exact in integers)
  return 100 * std::abs(decoded - reference) < 100 + 3 * std::abs(e0 - e1);
}

}  // namespace pvtc
