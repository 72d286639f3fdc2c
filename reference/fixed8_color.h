// The fixed8 pipeline's transfer lookup and blend (llvmpipe: 8-bit source and destination between blends)
// on the four channels at once: SSE2 where built, 16-bit lanes; the same bytes as transfer_lookup_fast()
// and blend_premultiplied_over(), which stay the model (blend_test.cpp checks every weight, value and factor).
//   lerp8:  a + ((w·(b − a) + 128) >> 8) = ((256 − w)·a + w·b + 128) >> 8, since 256·a is a multiple of 256;
//           every term is below 2^16, so unsigned 16-bit lanes hold it exactly.
//   blend:  M(d, f) = (p + (p >> 8) + 128) >> 8 with p = d·f ≤ 65025: also below 2^16; s + M saturates at 255.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "reference/blend.h"
#include "reference/fast_taps.h"
#include "reference/texel.h"

namespace pvtc::reference {

#if defined(__SSE2__)

struct Fixed8Color {
  __m128i lanes = _mm_setzero_si128();  // R, G, B, A in the low four 16-bit lanes
};

inline __m128i texel_lanes(const Texel& t) {
  uint32_t bytes;
  std::memcpy(&bytes, t.data(), 4);
  return _mm_unpacklo_epi8(_mm_cvtsi32_si128(int32_t(bytes)), _mm_setzero_si128());
}

// transfer_lookup_fast(table, s), in lanes.
inline __m128i transfer_lookup_lanes(const Texel* table, float s) {
  const Taps t = clamp_taps(s, float(kTransferTableSize) * 256.0f, int32_t(kTransferTableSize));
  const __m128i a = texel_lanes(table[t.i0]), b = texel_lanes(table[t.i1]);
  const __m128i wa = _mm_set1_epi16(int16_t(256 - t.w)), wb = _mm_set1_epi16(int16_t(t.w));
  const __m128i sum = _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(a, wa), _mm_mullo_epi16(b, wb)), _mm_set1_epi16(128));
  return _mm_srli_epi16(sum, 8);
}

// blend_premultiplied_over(src, dst), in lanes.
inline __m128i blend_over_lanes(__m128i src, __m128i dst) {
  const __m128i f = _mm_sub_epi16(_mm_set1_epi16(255), _mm_shufflelo_epi16(src, _MM_SHUFFLE(3, 3, 3, 3)));
  const __m128i p = _mm_mullo_epi16(dst, f);
  const __m128i m = _mm_srli_epi16(_mm_add_epi16(_mm_add_epi16(p, _mm_srli_epi16(p, 8)), _mm_set1_epi16(128)), 8);
  return _mm_min_epi16(_mm_add_epi16(src, m), _mm_set1_epi16(255));
}

inline Fixed8Color fixed8_over(const Texel* table, float value, const Fixed8Color& dst) {
  return {blend_over_lanes(transfer_lookup_lanes(table, value), dst.lanes)};
}

inline Texel fixed8_texel(const Fixed8Color& c) {
  const uint32_t bytes = uint32_t(_mm_cvtsi128_si32(_mm_packus_epi16(c.lanes, c.lanes)));
  Texel t;
  std::memcpy(t.data(), &bytes, 4);
  return t;
}

#else

struct Fixed8Color {
  Texel texel{0, 0, 0, 0};
};

inline Fixed8Color fixed8_over(const Texel* table, float value, const Fixed8Color& dst) {
  return {blend_premultiplied_over(transfer_lookup_fast(table, value), dst.texel)};
}

inline Texel fixed8_texel(const Fixed8Color& c) { return c.texel; }

#endif

}  // namespace pvtc::reference
