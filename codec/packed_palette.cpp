#include "codec/packed_palette.h"

#include <array>
#include <iterator>

#include "codec/palette.h"

namespace pvtc {

namespace {
uint32_t pack(int e0, int e1, int p2, int p3) {
  return uint32_t(e0) | (uint32_t(e1) << 8) | (uint32_t(p2) << 16) | (uint32_t(p3) << 24);
}

void fill(DecodeProfile p, int bits, uint32_t* four, uint32_t* three) {
  const int n = 1 << bits;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const ChannelEntries e = channel_entries_lut(p, a, b, bits);
      const int e0 = expand_bits(a, bits), e1 = expand_bits(b, bits);
      four[a * n + b] = pack(e0, e1, e.p2, e.p3);
      three[a * n + b] = pack(e0, e1, e.mid, 0);  // 3-colour mode: entry 3 is black
    }
}

struct AllTables {
  std::array<PackedPalettes, std::size(kProfiles)> t;
  AllTables() {
    for (size_t i = 0; i < t.size(); ++i) {
      fill(DecodeProfile(i), 5, t[i].rb[1], t[i].rb[0]);
      fill(DecodeProfile(i), 6, t[i].g[1], t[i].g[0]);
    }
  }
};
}  // namespace

const PackedPalettes& packed_palettes(DecodeProfile p) {
  static const AllTables tables;  // 200 KiB, built once
  return tables.t.at(size_t(p));
}

}  // namespace pvtc
