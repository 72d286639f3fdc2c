// The AVX2 strip kernel. Only the functions marked PVTC_AVX2 use AVX2 (the target attribute, not -mavx2
// for the file), so nothing shared with other files — inline functions, templates — is compiled for a CPU
// that the program may not run on; fast_decode.cpp calls in here only where the CPU has AVX2.
#include "codec/fast_decode.h"

#include <stdexcept>

#include "util/endian.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

#define PVTC_AVX2 __attribute__((target("avx2")))

namespace pvtc::detail {
namespace {
// Texel rows (2h, 2h + 1) of four blocks, one byte per texel, in 128-bit lane order (lane 0 row 2h):
// byte 4q + c of a lane is column c of block q, so the row of 16 texels is stored as is. Each lane
// holds the four blocks' index words; the row byte is shifted down per lane, then spread as in the
// SSE2 kernel. `| 4q` selects block q's palette entries in the 16-byte lookup table.
PVTC_AVX2 inline __m256i row_pair_indices(__m256i codes, int h) {
  const __m256i shift = _mm256_setr_epi32(16 * h, 16 * h, 16 * h, 16 * h, 16 * h + 8, 16 * h + 8, 16 * h + 8, 16 * h + 8);
  const __m256i b = _mm256_and_si256(_mm256_srlv_epi32(codes, shift), _mm256_set1_epi32(0xFF));
  const __m256i x = _mm256_and_si256(_mm256_or_si256(b, _mm256_slli_epi32(b, 12)), _mm256_set1_epi32(0x000F000F));
  const __m256i i = _mm256_and_si256(_mm256_or_si256(x, _mm256_slli_epi32(x, 6)), _mm256_set1_epi32(0x03030303));
  return _mm256_or_si256(i, _mm256_setr_epi32(0, 0x04040404, 0x08080808, 0x0C0C0C0C, 0, 0x04040404, 0x08080808,
                                              0x0C0C0C0C));
}

// The 4-bit codes of rows (2h, 2h + 1), `alpha` holding each block's 32 bits of those two rows.
PVTC_AVX2 inline __m256i row_pair_codes(__m256i alpha) {
  const __m256i w = _mm256_and_si256(_mm256_srlv_epi32(alpha, _mm256_setr_epi32(0, 0, 0, 0, 16, 16, 16, 16)),
                                     _mm256_set1_epi32(0xFFFF));
  const __m256i x = _mm256_and_si256(_mm256_or_si256(w, _mm256_slli_epi32(w, 8)), _mm256_set1_epi32(0x00FF00FF));
  return _mm256_and_si256(_mm256_or_si256(x, _mm256_slli_epi32(x, 4)), _mm256_set1_epi32(0x0F0F0F0F));
}

PVTC_AVX2 inline __m256i lanes(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  return _mm256_broadcastsi128_si256(_mm_set_epi32(int(d), int(c), int(b), int(a)));
}

PVTC_AVX2 inline void store_rows(uint8_t* dst, uint64_t stride, __m256i v) {
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), _mm256_castsi256_si128(v));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + stride), _mm256_extracti128_si256(v, 1));
}
}  // namespace

// The CCC as in the SSE2 kernel: a saturating add of max(offset, 0), a saturating subtract of max(7 - k, 0).
PVTC_AVX2 void decode_strips_avx2(const StripJob& job) {
  const uint32_t bb = job.bc2 ? 16 : 8, co = job.bc2 ? 8 : 0;
  const __m256i one = _mm256_set1_epi8(1), seven = _mm256_set1_epi8(7);
  for (uint32_t s = 0; s < job.strips; ++s) {
    const uint8_t* b = job.blocks + uint64_t(s) * 4 * bb;
    uint32_t pal[4][3], codes[4], alo[4] = {}, ahi[4] = {};
    for (int q = 0; q < 4; ++q) {
      const uint8_t* c = b + q * bb + co;
      block_palettes(*job.pal, load_le32(c), job.bc2, pal[q]);
      codes[q] = load_le32(c + 4);
      if (job.bc2) alo[q] = load_le32(b + q * bb), ahi[q] = load_le32(b + q * bb + 4);
    }
    const __m256i C = lanes(codes[0], codes[1], codes[2], codes[3]);
    __m256i T[3];
    for (int ch = 0; ch < 3; ++ch) T[ch] = lanes(pal[0][ch], pal[1][ch], pal[2][ch], pal[3][ch]);
    const uint32_t* half[2] = {alo, ahi};
    for (int h = 0; h < 2; ++h) {
      const __m256i idx = row_pair_indices(C, h);
      __m256i pos = _mm256_setzero_si256(), neg = _mm256_setzero_si256();
      if (job.ccc != CccMode::None) {
        const __m256i k = row_pair_codes(lanes(half[h][0], half[h][1], half[h][2], half[h][3]));
        __m256i kp = k;
        if (job.ccc == CccMode::Thesis) kp = _mm256_add_epi8(k, _mm256_and_si256(_mm256_srli_epi16(k, 3), one));
        pos = _mm256_subs_epu8(kp, seven);
        neg = _mm256_subs_epu8(seven, k);
      }
      for (int ch = 0; ch < 3; ++ch) {
        __m256i v = _mm256_shuffle_epi8(T[ch], idx);
        if (job.ccc != CccMode::None) v = _mm256_subs_epu8(_mm256_adds_epu8(v, pos), neg);
        store_rows(job.out[ch] + uint64_t(s) * 16 + uint64_t(2 * h) * job.stride, job.stride, v);
      }
    }
  }
}

}  // namespace pvtc::detail
#else
namespace pvtc::detail {
void decode_strips_avx2(const StripJob&) { throw std::logic_error("decode_strips_avx2: not an x86-64 build"); }
}  // namespace pvtc::detail
#endif
