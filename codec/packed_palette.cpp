#include "codec/packed_palette.h"

#include <array>
#include <iterator>

#include "codec/palette.h"

namespace pvtc {

namespace {
uint32_t pack(const std::array<int, 4>& e) {
  return uint32_t(e[0]) | (uint32_t(e[1]) << 8) | (uint32_t(e[2]) << 16) | (uint32_t(e[3]) << 24);
}

void fill(DecodeProfile p, int bits, uint32_t* four, uint32_t* three) {
  const int n = 1 << bits;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      four[a * n + b] = pack(channel_palette(p, a, b, bits, true));
      three[a * n + b] = pack(channel_palette(p, a, b, bits, false));
    }
}

struct AllTables {
  std::array<PackedPalettes, kProfileCount> t;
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
