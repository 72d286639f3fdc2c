#include "codec/astc_endpoints.h"

#include <algorithm>

namespace pvtc::astc {
namespace {

using Ints = std::array<int, 4>;

// Moves the top bit of the offset `a` into the base `b` and makes `a` a signed 6-bit offset.
void bit_transfer_signed(int& a, int& b) {
  b >>= 1;
  b |= a & 0x80;
  a >>= 1;
  a &= 0x3F;
  if (a & 0x20) a -= 0x40;
}

Ints blue_contract(int r, int g, int b, int a) { return {(r + b) >> 1, (g + b) >> 1, b, a}; }

Rgba8 clamp8(const Ints& c) {
  Rgba8 out{};
  for (int i = 0; i < 4; ++i) out[i] = uint8_t(std::clamp(c[i], 0, 255));
  return out;
}

// Modes 8 and 12 (direct) and 9 and 13 (base+offset): RGB(A) pairs, with blue contraction where the
// encoder swapped the endpoints to say so.
void rgba_direct(const int* v, int a0, int a1, Ints& e0, Ints& e1) {
  if (v[1] + v[3] + v[5] >= v[0] + v[2] + v[4]) {
    e0 = {v[0], v[2], v[4], a0};
    e1 = {v[1], v[3], v[5], a1};
  } else {
    e0 = blue_contract(v[1], v[3], v[5], a1);
    e1 = blue_contract(v[0], v[2], v[4], a0);
  }
}

void rgba_offset(int* v, int a0, int a1, Ints& e0, Ints& e1) {
  bit_transfer_signed(v[1], v[0]);
  bit_transfer_signed(v[3], v[2]);
  bit_transfer_signed(v[5], v[4]);
  if (v[1] + v[3] + v[5] >= 0) {
    e0 = {v[0], v[2], v[4], a0};
    e1 = {v[0] + v[1], v[2] + v[3], v[4] + v[5], a1};
  } else {
    e0 = blue_contract(v[0] + v[1], v[2] + v[3], v[4] + v[5], a1);
    e1 = blue_contract(v[0], v[2], v[4], a0);
  }
}

constexpr std::string_view kCemNames[16] = {"LDR luminance direct",
                                            "LDR luminance base+offset",
                                            "HDR luminance large range",
                                            "HDR luminance small range",
                                            "LDR luminance+alpha direct",
                                            "LDR luminance+alpha base+offset",
                                            "LDR RGB base+scale",
                                            "HDR RGB base+scale",
                                            "LDR RGB direct",
                                            "LDR RGB base+offset",
                                            "LDR RGB base+scale plus two alpha",
                                            "HDR RGB direct",
                                            "LDR RGBA direct",
                                            "LDR RGBA base+offset",
                                            "HDR RGB direct plus LDR alpha",
                                            "HDR RGB direct plus HDR alpha"};

}  // namespace

std::string_view cem_name(uint32_t cem) { return cem < 16 ? kCemNames[cem] : "?"; }

bool decode_endpoints(uint32_t cem, const uint8_t* values, Rgba8& e0, Rgba8& e1) {
  if (cem > 15 || cem_is_hdr(cem)) return false;
  int v[8] = {};
  for (uint32_t i = 0; i < cem_value_count(cem); ++i) v[i] = values[i];
  Ints a{}, b{};
  switch (cem) {
    case 0:
      a = {v[0], v[0], v[0], 255};
      b = {v[1], v[1], v[1], 255};
      break;
    case 1: {
      const int l0 = (v[0] >> 2) | (v[1] & 0xC0), l1 = std::min(l0 + (v[1] & 0x3F), 255);
      a = {l0, l0, l0, 255};
      b = {l1, l1, l1, 255};
      break;
    }
    case 4:
      a = {v[0], v[0], v[0], v[2]};
      b = {v[1], v[1], v[1], v[3]};
      break;
    case 5:
      bit_transfer_signed(v[1], v[0]);
      bit_transfer_signed(v[3], v[2]);
      a = {v[0], v[0], v[0], v[2]};
      b = {v[0] + v[1], v[0] + v[1], v[0] + v[1], v[2] + v[3]};
      break;
    case 6:
    case 10: {
      const int a0 = cem == 6 ? 255 : v[4], a1 = cem == 6 ? 255 : v[5];
      a = {(v[0] * v[3]) >> 8, (v[1] * v[3]) >> 8, (v[2] * v[3]) >> 8, a0};
      b = {v[0], v[1], v[2], a1};
      break;
    }
    case 8:
      rgba_direct(v, 255, 255, a, b);
      break;
    case 12:
      rgba_direct(v, v[6], v[7], a, b);
      break;
    case 9:
      rgba_offset(v, 255, 255, a, b);
      break;
    case 13:
      bit_transfer_signed(v[7], v[6]);
      rgba_offset(v, v[6], v[6] + v[7], a, b);
      break;
  }
  e0 = clamp8(a);
  e1 = clamp8(b);
  return true;
}

}  // namespace pvtc::astc
