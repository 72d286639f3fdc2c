// Blending into an RGBA8 target as llvmpipe does it (SPEC §7): each product of 8-bit values is
// M(a, b) = (a·b + ((a·b) >> 8) + 128) >> 8, which equals round(a·b / 255) except for 24 (a, b) pairs
// where it is one lower; sums saturate at 255. Alpha uses the same factors as colour.
#pragma once

#include <algorithm>
#include <cstdint>

#include "reference/float32_filter.h"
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

// The float32 blend (BlendModel::Float32, softpipe): the destination is a float framebuffer tile (cleared
// to the float clear colour, converted to 8 bits only when the tile is written back); per channel
// out = clamp01(s + D · (1 − s.a)) with s = clamp01(source), 1 − s.a computed once, two fp32 roundings.
inline float clamp01(float x) { return x > 0.0f ? (x > 1.0f ? 1.0f : x) : 0.0f; }

inline ColorF blend_premultiplied_over_f32(const ColorF& src, const ColorF& dst) {
  const float sa = clamp01(src[3]);
  const float one_minus = 1.0f - sa;
  ColorF out;
  for (int c = 0; c < 4; ++c) {
    const float s = c == 3 ? sa : clamp01(src[c]);
    const float d = dst[c] * one_minus;
    out[c] = clamp01(s + d);
  }
  return out;
}

// (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) on the float tile: s.c · s.a + D.c · (1 − s.a), alpha likewise.
inline ColorF blend_alpha_over_f32(const ColorF& src, const ColorF& dst) {
  ColorF s;
  for (int c = 0; c < 4; ++c) s[c] = clamp01(src[c]);
  const float one_minus = 1.0f - s[3];
  ColorF out;
  for (int c = 0; c < 4; ++c) {
    const float a = s[c] * s[3];
    const float d = dst[c] * one_minus;
    out[c] = clamp01(a + d);
  }
  return out;
}

}  // namespace pvtc::reference
