// Blending into an RGBA8 target as llvmpipe does it (SPEC §7): each product of 8-bit values is
// M(a, b) = (a·b + ((a·b) >> 8) + 128) >> 8, which equals round(a·b / 255) except for 24 (a, b) pairs
// where it is one lower; sums saturate at 255. Alpha uses the same factors as colour.
#pragma once

#include <algorithm>
#include <cstdint>

#include "reference/texel.h"

namespace pvtc::reference {

inline uint8_t blend_mul(uint8_t a, uint8_t b) {
  const uint32_t p = uint32_t(a) * b;
  return uint8_t((p + (p >> 8) + 128) >> 8);
}

// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA): premultiplied "over", the compositing of SPEC §6.
inline Texel blend_premultiplied_over(const Texel& src, const Texel& dst) {
  Texel out;
  for (int c = 0; c < 4; ++c) out[c] = uint8_t(std::min(255, src[c] + blend_mul(dst[c], uint8_t(255 - src[3]))));
  return out;
}

// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA): straight-alpha "over".
inline Texel blend_alpha_over(const Texel& src, const Texel& dst) {
  Texel out;
  for (int c = 0; c < 4; ++c)
    out[c] = uint8_t(std::min(255, blend_mul(src[c], src[3]) + blend_mul(dst[c], uint8_t(255 - src[3]))));
  return out;
}

}  // namespace pvtc::reference
