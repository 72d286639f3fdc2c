#include "codec/astc_ise.h"

#include <array>
#include <cstddef>

namespace pvtc::astc {
namespace {

// The specification's decoding of 8 packed bits into five trits and of 7 bits into three quints, as
// tables built once at compile time.
constexpr uint32_t bit(uint32_t v, uint32_t i) { return (v >> i) & 1; }

constexpr std::array<std::array<uint8_t, 5>, 256> make_trit_table() {
  std::array<std::array<uint8_t, 5>, 256> table{};
  for (uint32_t t = 0; t < 256; ++t) {
    uint32_t c, t4, t3;
    if (((t >> 2) & 7) == 7) {
      c = ((t >> 5) << 2) | (t & 3);
      t4 = t3 = 2;
    } else {
      c = t & 0x1F;
      if (((t >> 5) & 3) == 3) {
        t4 = 2;
        t3 = bit(t, 7);
      } else {
        t4 = bit(t, 7);
        t3 = (t >> 5) & 3;
      }
    }
    uint32_t t2, t1, t0;
    if ((c & 3) == 3) {
      t2 = 2;
      t1 = bit(c, 4);
      t0 = (bit(c, 3) << 1) | (bit(c, 2) & ~bit(c, 3) & 1);
    } else if (((c >> 2) & 3) == 3) {
      t2 = t1 = 2;
      t0 = c & 3;
    } else {
      t2 = bit(c, 4);
      t1 = (c >> 2) & 3;
      t0 = (bit(c, 1) << 1) | (bit(c, 0) & ~bit(c, 1) & 1);
    }
    table[t] = {uint8_t(t0), uint8_t(t1), uint8_t(t2), uint8_t(t3), uint8_t(t4)};
  }
  return table;
}

constexpr std::array<std::array<uint8_t, 3>, 128> make_quint_table() {
  std::array<std::array<uint8_t, 3>, 128> table{};
  for (uint32_t q = 0; q < 128; ++q) {
    uint32_t q2, q1, q0;
    if (((q >> 1) & 3) == 3 && ((q >> 5) & 3) == 0) {
      q2 = (bit(q, 0) << 2) | ((bit(q, 4) & ~bit(q, 0) & 1) << 1) | (bit(q, 3) & ~bit(q, 0) & 1);
      q1 = q0 = 4;
    } else {
      uint32_t c;
      if (((q >> 1) & 3) == 3) {
        q2 = 4;
        c = (((q >> 3) & 3) << 3) | ((~(q >> 5) & 3) << 1) | bit(q, 0);
      } else {
        q2 = (q >> 5) & 3;
        c = q & 0x1F;
      }
      if ((c & 7) == 5) {
        q1 = 4;
        q0 = (c >> 3) & 3;
      } else {
        q1 = (c >> 3) & 3;
        q0 = c & 7;
      }
    }
    table[q] = {uint8_t(q0), uint8_t(q1), uint8_t(q2)};
  }
  return table;
}

constexpr auto kTrits = make_trit_table();
constexpr auto kQuints = make_quint_table();

// Unquantisation of a trit or quint range: value = D·C + B (D the trit/quint, B the plain bits above
// bit 0 spread by the table's pattern), XOR-ed with bit 0 replicated, then folded as the tables say.
// `pattern` is the specification's B column, most significant bit first: '0' or the plain bit it copies
// ('b' = bit 1, 'c' = bit 2, ...).
struct Unquant {
  uint8_t range;
  uint16_t c;
  const char* pattern;
};
constexpr Unquant kWeightUnquant[] = {
    {4, 50, "0000000"}, {6, 28, "0000000"}, {7, 23, "b000b0b"}, {9, 13, "b0000b0"}, {10, 11, "cb000cb"}};
constexpr Unquant kColourUnquant[] = {{4, 204, "000000000"}, {6, 113, "000000000"}, {7, 93, "b000b0bb0"},
                                      {9, 54, "b0000bb00"},  {10, 44, "cb000cbcb"}, {12, 26, "cb0000cbc"},
                                      {13, 22, "dcb000dcb"}, {15, 13, "dcb0000dc"}, {16, 11, "edcb000ed"},
                                      {18, 6, "edcb0000e"},  {19, 5, "fedcb000f"}};

constexpr uint32_t spread(const char* pattern, uint32_t m) {
  uint32_t b = 0;
  for (const char* p = pattern; *p; ++p) b = (b << 1) | (*p == '0' ? 0 : bit(m, uint32_t(*p - 'a')));
  return b;
}

// Replicates the `n`-bit value v to fill `to` bits.
constexpr uint32_t replicate(uint32_t v, uint32_t n, uint32_t to) {
  uint32_t out = 0;
  for (int shift = int(to) - int(n); shift > -int(n); shift -= int(n)) out |= shift >= 0 ? v << shift : v >> -shift;
  return out & ((1u << to) - 1);
}

template <size_t N>
constexpr uint32_t unquant_tq(const Unquant (&table)[N], uint8_t range, uint32_t value, uint32_t top_bit) {
  const IseRange& r = kIseRanges[range];
  for (const Unquant& u : table) {
    if (u.range != range) continue;
    const uint32_t m = value & ((1u << r.bits) - 1), d = value >> r.bits;
    const uint32_t a = (m & 1) ? (2u << top_bit) - 1 : 0;  // bit 0 replicated over top_bit+1 bits
    const uint32_t t = (d * u.c + spread(u.pattern, m)) ^ a;
    return (a & (1u << (top_bit - 1))) | (t >> 2);
  }
  return 0;
}

constexpr std::array<std::array<uint8_t, 32>, kWeightRangeCount> make_weight_table() {
  std::array<std::array<uint8_t, 32>, kWeightRangeCount> table{};
  for (uint8_t range = 0; range < kWeightRangeCount; ++range) {
    const IseRange& r = kIseRanges[range];
    for (uint32_t v = 0; v < r.levels; ++v) {
      if (r.bits == 0) {  // 3 and 5 levels: 0..64 evenly
        table[range][v] = uint8_t(v * 64 / (r.levels - 1));
        continue;
      }
      const uint32_t w =
          r.trits == 0 && r.quints == 0 ? replicate(v, r.bits, 6) : unquant_tq(kWeightUnquant, range, v, 6);
      table[range][v] = uint8_t(w > 32 ? w + 1 : w);  // 0..63 stretched to 0..64
    }
  }
  return table;
}

constexpr std::array<std::array<uint8_t, 256>, kIseRangeCount> make_colour_table() {
  std::array<std::array<uint8_t, 256>, kIseRangeCount> table{};
  for (uint8_t range = kMinColourRange; range < kIseRangeCount; ++range) {
    const IseRange& r = kIseRanges[range];
    for (uint32_t v = 0; v < r.levels; ++v)
      table[range][v] =
          uint8_t(r.trits == 0 && r.quints == 0 ? replicate(v, r.bits, 8) : unquant_tq(kColourUnquant, range, v, 8));
  }
  return table;
}

constexpr auto kWeightTable = make_weight_table();
constexpr auto kColourTable = make_colour_table();

}  // namespace

Bits128 Bits128::from_bytes(const uint8_t* bytes) {
  Bits128 b;
  for (int i = 7; i >= 0; --i) {
    b.lo = (b.lo << 8) | bytes[i];
    b.hi = (b.hi << 8) | bytes[8 + i];
  }
  return b;
}

uint32_t Bits128::read(uint32_t pos, uint32_t n) const {
  if (n == 0 || pos >= 128) return 0;
  uint64_t v = pos < 64 ? (lo >> pos) | (pos == 0 ? 0 : hi << (64 - pos)) : hi >> (pos - 64);
  return uint32_t(v & ((uint64_t(1) << n) - 1));
}

Bits128 Bits128::reversed() const {
  auto rev = [](uint64_t v) {
    uint64_t r = 0;
    for (int i = 0; i < 64; ++i, v >>= 1) r = (r << 1) | (v & 1);
    return r;
  };
  return {rev(hi), rev(lo)};
}

uint32_t ise_bit_count(uint32_t count, uint8_t range) {
  const IseRange& r = kIseRanges[range];
  return count * r.bits + (r.trits ? (8 * count + 4) / 5 : 0) + (r.quints ? (7 * count + 2) / 3 : 0);
}

void ise_decode(const Bits128& bits, uint32_t start, uint32_t count, uint8_t range, uint8_t* out) {
  const IseRange& r = kIseRanges[range];
  const uint32_t end = start + ise_bit_count(count, range);
  uint32_t pos = start;
  // Reads n bits at pos, those at or past the sequence's end as 0.
  auto take = [&](uint32_t n) {
    uint32_t v = pos >= end ? 0 : bits.read(pos, n) & ((1u << (end - pos < n ? end - pos : n)) - 1);
    pos += n;
    return v;
  };
  if (r.trits || r.quints) {
    // A group is 5 trit values (8 packed bits split 2,2,1,2,1 after each value's plain bits) or 3 quint
    // values (7 bits split 3,2,2).
    static constexpr uint8_t kTritSplit[] = {2, 2, 1, 2, 1}, kQuintSplit[] = {3, 2, 2};
    const uint32_t group = r.trits ? 5 : 3;
    const uint8_t* split = r.trits ? kTritSplit : kQuintSplit;
    for (uint32_t first = 0; first < count; first += group) {
      uint32_t m[5] = {}, packed = 0, shift = 0;
      for (uint32_t i = 0; i < group; ++i) {
        m[i] = take(r.bits);
        packed |= take(split[i]) << shift;
        shift += split[i];
      }
      for (uint32_t i = 0; i < group && first + i < count; ++i) {
        const uint32_t d = r.trits ? kTrits[packed][i] : kQuints[packed][i];
        out[first + i] = uint8_t((d << r.bits) | m[i]);
      }
    }
  } else {
    for (uint32_t i = 0; i < count; ++i) out[i] = uint8_t(take(r.bits));
  }
}

uint8_t unquantise_weight(uint8_t range, uint8_t value) { return kWeightTable[range][value]; }
uint8_t unquantise_colour(uint8_t range, uint8_t value) { return kColourTable[range][value]; }

}  // namespace pvtc::astc
