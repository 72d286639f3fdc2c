#include "codec/astc_partition.h"

namespace pvtc::astc {
namespace {

uint32_t hash52(uint32_t p) {
  p ^= p >> 15;
  p -= p << 17;
  p += p << 7;
  p += p << 4;
  p ^= p >> 5;
  p += p << 16;
  p ^= p >> 7;
  p ^= p >> 3;
  p ^= p << 6;
  p ^= p >> 17;
  return p;
}

}  // namespace

uint32_t partition_of(uint32_t seed, uint32_t count, uint32_t x, uint32_t y, uint32_t z, bool small_block) {
  if (count <= 1) return 0;
  if (small_block) {
    x <<= 1;
    y <<= 1;
    z <<= 1;
  }
  seed += (count - 1) * 1024;
  const uint32_t rnum = hash52(seed);
  // Twelve 4-bit fields of the hash (the last one wraps around), squared, then shifted by amounts the
  // seed's low bits choose.
  static constexpr uint8_t kField[12] = {0, 4, 8, 12, 16, 20, 24, 28, 18, 22, 26, 30};
  uint32_t s[12];
  for (int i = 0; i < 12; ++i) {
    const uint32_t f = ((rnum >> kField[i]) | (kField[i] == 30 ? rnum << 2 : 0)) & 0xF;
    s[i] = f * f;
  }
  uint32_t sh1, sh2;
  if (seed & 1) {
    sh1 = (seed & 2) ? 4 : 5;
    sh2 = count == 3 ? 6 : 5;
  } else {
    sh1 = count == 3 ? 6 : 5;
    sh2 = (seed & 2) ? 4 : 5;
  }
  const uint32_t sh3 = (seed & 0x10) ? sh1 : sh2;
  for (int i = 0; i < 8; ++i) s[i] >>= (i & 1) ? sh2 : sh1;
  for (int i = 8; i < 12; ++i) s[i] >>= sh3;

  uint32_t a = (s[0] * x + s[1] * y + s[10] * z + (rnum >> 14)) & 0x3F;
  uint32_t b = (s[2] * x + s[3] * y + s[11] * z + (rnum >> 10)) & 0x3F;
  uint32_t c = (s[4] * x + s[5] * y + s[8] * z + (rnum >> 6)) & 0x3F;
  uint32_t d = (s[6] * x + s[7] * y + s[9] * z + (rnum >> 2)) & 0x3F;
  if (count < 4) d = 0;
  if (count < 3) c = 0;
  if (a >= b && a >= c && a >= d) return 0;
  if (b >= c && b >= d) return 1;
  if (c >= d) return 2;
  return 3;
}

}  // namespace pvtc::astc
