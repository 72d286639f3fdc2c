// ASTC's integer sequence encoding (ISE): the ranges a block's weights and colour endpoint values are
// quantised to, reading a sequence of them out of a block, and turning them back into 0..64 weights and
// 0..255 endpoint values (Khronos Data Format Specification, ASTC "Integer Sequence Encoding" and the
// "Weight/Color Unquantization" tables).
#pragma once

#include <cstdint>

namespace pvtc::astc {

// A block's 128 bits, bit 0 = bit 0 of byte 0 (little-endian assembly, never a pointer cast).
struct Bits128 {
  uint64_t lo = 0, hi = 0;
  static Bits128 from_bytes(const uint8_t* bytes);
  // `n` (≤ 32) bits from bit `pos` on, bit `pos` lowest; bits past 127 read as 0.
  uint32_t read(uint32_t pos, uint32_t n) const;
  // Bit i of the result is bit 127−i of this: the weights are stored from the top of the block down.
  Bits128 reversed() const;
};

// One quantisation range: `levels` values, each `bits` plain bits plus one trit or one quint (or neither).
struct IseRange {
  uint16_t levels;
  uint8_t trits, quints, bits;
};

// The 21 ranges in the specification's order; weights use the first 12 (2..32 levels), colour endpoint
// values any from index 4 (6 levels) up.
inline constexpr IseRange kIseRanges[] = {
    {2, 0, 0, 1},  {3, 1, 0, 0},  {4, 0, 0, 2},  {5, 0, 1, 0},   {6, 1, 0, 1},   {8, 0, 0, 3},   {10, 0, 1, 1},
    {12, 1, 0, 2}, {16, 0, 0, 4}, {20, 0, 1, 2}, {24, 1, 0, 3},  {32, 0, 0, 5},  {40, 0, 1, 3},  {48, 1, 0, 4},
    {64, 0, 0, 6}, {80, 0, 1, 4}, {96, 1, 0, 5}, {128, 0, 0, 7}, {160, 0, 1, 5}, {192, 1, 0, 6}, {256, 0, 0, 8}};
inline constexpr uint8_t kIseRangeCount = sizeof(kIseRanges) / sizeof(kIseRanges[0]);
inline constexpr uint8_t kWeightRangeCount = 12;
inline constexpr uint8_t kMinColourRange = 4;

// Bits a sequence of `count` values of range `range` takes.
uint32_t ise_bit_count(uint32_t count, uint8_t range);

// Reads `count` values of range `range` from `bits`, starting at bit `start`; bits past the sequence's
// own length read as 0 (the specification's rule for a last, partial trit or quint group).
void ise_decode(const Bits128& bits, uint32_t start, uint32_t count, uint8_t range, uint8_t* out);

// A weight of range `range` (index < kWeightRangeCount) as 0..64.
uint8_t unquantise_weight(uint8_t range, uint8_t value);
// A colour endpoint value of range `range` (index ≥ kMinColourRange) as 0..255.
uint8_t unquantise_colour(uint8_t range, uint8_t value);

}  // namespace pvtc::astc
