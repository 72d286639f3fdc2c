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
  const __m256i shift =
      _mm256_setr_epi32(16 * h, 16 * h, 16 * h, 16 * h, 16 * h + 8, 16 * h + 8, 16 * h + 8, 16 * h + 8);
  const __m256i b = _mm256_and_si256(_mm256_srlv_epi32(codes, shift), _mm256_set1_epi32(0xFF));
  const __m256i x = _mm256_and_si256(_mm256_or_si256(b, _mm256_slli_epi32(b, 12)), _mm256_set1_epi32(0x000F000F));
  const __m256i i = _mm256_and_si256(_mm256_or_si256(x, _mm256_slli_epi32(x, 6)), _mm256_set1_epi32(0x03030303));
  return _mm256_or_si256(
      i, _mm256_setr_epi32(0, 0x04040404, 0x08080808, 0x0C0C0C0C, 0, 0x04040404, 0x08080808, 0x0C0C0C0C));
}

// The 4-bit codes of rows (2h, 2h + 1), `alpha` holding each block's 32 bits of those two rows.
PVTC_AVX2 inline __m256i row_pair_codes(__m256i alpha) {
  const __m256i w = _mm256_and_si256(_mm256_srlv_epi32(alpha, _mm256_setr_epi32(0, 0, 0, 0, 16, 16, 16, 16)),
                                     _mm256_set1_epi32(0xFFFF));
  const __m256i x = _mm256_and_si256(_mm256_or_si256(w, _mm256_slli_epi32(w, 8)), _mm256_set1_epi32(0x00FF00FF));
  return _mm256_and_si256(_mm256_or_si256(x, _mm256_slli_epi32(x, 4)), _mm256_set1_epi32(0x0F0F0F0F));
}

// The four blocks of a strip: their index words (C, both lanes), each channel's four packed palette words
// as a 16-byte lookup table (T, both lanes) and for BC2 the two halves of their alpha, one block a lane.
PVTC_AVX2 inline void load_strip(const uint8_t* b, bool bc2, const int* rb, const int* g, __m256i& C, __m256i T[3],
                                 __m128i alpha[2]) {
  const __m128i m5 = _mm_set1_epi32(31), m6 = _mm_set1_epi32(63), m16 = _mm_set1_epi32(0xFFFF);
  __m128i c01, codes;
  alpha[0] = alpha[1] = _mm_setzero_si128();
  if (!bc2) {
    const __m256i y = _mm256_permutevar8x32_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(b)),
                                                  _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
    c01 = _mm256_castsi256_si128(y);
    codes = _mm256_extracti128_si256(y, 1);
  } else {
    __m128i x[4];
    for (int q = 0; q < 4; ++q) x[q] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 16 * q));
    const __m128i t0 = _mm_unpacklo_epi32(x[0], x[1]), t1 = _mm_unpacklo_epi32(x[2], x[3]);
    const __m128i t2 = _mm_unpackhi_epi32(x[0], x[1]), t3 = _mm_unpackhi_epi32(x[2], x[3]);
    alpha[0] = _mm_unpacklo_epi64(t0, t1);
    alpha[1] = _mm_unpackhi_epi64(t0, t1);
    c01 = _mm_unpacklo_epi64(t2, t3);
    codes = _mm_unpackhi_epi64(t2, t3);
  }
  // The table indices of packed_palette.h's block_palettes, four lanes at once; BC2 is always 4-colour.
  const __m128i c0 = _mm_and_si128(c01, m16), c1 = _mm_srli_epi32(c01, 16);
  const __m128i four = _mm_or_si128(_mm_set1_epi32(bc2 ? -1 : 0), _mm_cmpgt_epi32(c0, c1));
  const __m128i ri = _mm_add_epi32(_mm_or_si128(_mm_slli_epi32(_mm_srli_epi32(c0, 11), 5), _mm_srli_epi32(c1, 11)),
                                   _mm_and_si128(four, _mm_set1_epi32(1024)));
  const __m128i gi = _mm_add_epi32(_mm_or_si128(_mm_slli_epi32(_mm_and_si128(_mm_srli_epi32(c0, 5), m6), 6),
                                                _mm_and_si128(_mm_srli_epi32(c1, 5), m6)),
                                   _mm_and_si128(four, _mm_set1_epi32(4096)));
  const __m128i bi = _mm_add_epi32(_mm_or_si128(_mm_slli_epi32(_mm_and_si128(c0, m5), 5), _mm_and_si128(c1, m5)),
                                   _mm_and_si128(four, _mm_set1_epi32(1024)));
  C = _mm256_broadcastsi128_si256(codes);
  T[0] = _mm256_broadcastsi128_si256(_mm_i32gather_epi32(rb, ri, 4));
  T[1] = _mm256_broadcastsi128_si256(_mm_i32gather_epi32(g, gi, 4));
  T[2] = _mm256_broadcastsi128_si256(_mm_i32gather_epi32(rb, bi, 4));
}

PVTC_AVX2 inline void store_rows(uint8_t* dst, uint64_t stride, __m256i v) {
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), _mm256_castsi256_si128(v));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + stride), _mm256_extracti128_si256(v, 1));
}
}  // namespace

// The CCC as in the SSE2 kernel: a saturating add of max(offset, 0), a saturating subtract of max(7 - k, 0).
PVTC_AVX2 void decode_strips_avx2(const StripJob& job) {
  const uint32_t bb = job.bc2 ? 16 : 8;
  const __m256i one = _mm256_set1_epi8(1), seven = _mm256_set1_epi8(7);
  const int* rb = reinterpret_cast<const int*>(&job.pal->rb[0][0]);  // [three, four] x 1024 words
  const int* g = reinterpret_cast<const int*>(&job.pal->g[0][0]);    // [three, four] x 4096 words
  for (uint32_t s = 0; s < job.strips; ++s) {
    const uint8_t* b = job.blocks + uint64_t(s) * 4 * bb;
    __m256i C, T[3];
    __m128i alpha[2];
    load_strip(b, job.bc2, rb, g, C, T, alpha);
    for (int h = 0; h < 2; ++h) {
      const __m256i idx = row_pair_indices(C, h);
      __m256i pos = _mm256_setzero_si256(), neg = _mm256_setzero_si256();
      if (job.ccc != CccMode::None) {
        const __m256i k = row_pair_codes(_mm256_broadcastsi128_si256(alpha[h]));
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

// One channel, and for BC2 17·a4 interleaved after each value (two bytes a texel), for the reference renderer.
PVTC_AVX2 void decode_channel_strips_avx2(const uint8_t* blocks, uint32_t strips, const PackedPalettes& pal, bool bc2,
                                          uint32_t channel, uint8_t* out, uint64_t stride) {
  const uint32_t bb = bc2 ? 16 : 8;
  const int* rb = reinterpret_cast<const int*>(&pal.rb[0][0]);
  const int* g = reinterpret_cast<const int*>(&pal.g[0][0]);
  for (uint32_t s = 0; s < strips; ++s) {
    __m256i C, T[3];
    __m128i alpha[2];
    load_strip(blocks + uint64_t(s) * 4 * bb, bc2, rb, g, C, T, alpha);
    for (int h = 0; h < 2; ++h) {
      const __m256i v = _mm256_shuffle_epi8(T[channel], row_pair_indices(C, h));
      if (!bc2) {
        store_rows(out + uint64_t(s) * 16 + uint64_t(2 * h) * stride, stride, v);
        continue;
      }
      const __m256i k = row_pair_codes(_mm256_broadcastsi128_si256(alpha[h]));
      const __m256i a8 = _mm256_or_si256(k, _mm256_slli_epi16(k, 4));  // 17·k, k < 16: no carry between bytes
      const __m256i lo = _mm256_unpacklo_epi8(v, a8), hi = _mm256_unpackhi_epi8(v, a8);
      uint8_t* dst = out + 2 * (uint64_t(s) * 16 + uint64_t(2 * h) * stride);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), _mm256_permute2x128_si256(lo, hi, 0x20));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 2 * stride), _mm256_permute2x128_si256(lo, hi, 0x31));
    }
  }
}

// RGBA texels, one block at a time, two texel rows a register. The block's palette as one 16-byte table
// (entry e's R, G, B, A at bytes 4e..4e+3: the three packed channel words transposed by a shuffle), and
// per texel the byte offsets 4·index + 0..3 into it. BC2: the table's alpha is 0 and 17·a4 is or-ed in.
PVTC_AVX2 void decode_rgba_blocks_avx2(const uint8_t* blocks, uint32_t count, const PackedPalettes& pal, bool bc2,
                                       Rgba8* out, uint64_t stride) {
  const uint32_t bb = bc2 ? 16 : 8, co = bc2 ? 8 : 0;
  const __m128i transpose = _mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  const __m256i byte0 = _mm256_setr_epi8(0, 0, 0, 0, 4, 4, 4, 4, 8, 8, 8, 8, 12, 12, 12, 12, 0, 0, 0, 0, 4, 4, 4, 4, 8,
                                         8, 8, 8, 12, 12, 12, 12);
  const __m256i lane_bytes = _mm256_set1_epi32(0x03020100);
  const __m256i three = _mm256_set1_epi32(3), fifteen = _mm256_set1_epi32(15);
  const __m256i index_shift[2] = {_mm256_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14),
                                  _mm256_setr_epi32(16, 18, 20, 22, 24, 26, 28, 30)};
  const __m256i alpha_shift = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  uint8_t* const base = reinterpret_cast<uint8_t*>(out);
  const uint64_t row_bytes = 4 * stride;
  for (uint32_t i = 0; i < count; ++i) {
    const uint8_t* b = blocks + uint64_t(i) * bb;
    const uint8_t* c = b + co;
    uint32_t p[3];
    block_palettes(pal, load_le32(c), bc2, p);
    const __m128i table128 = _mm_shuffle_epi8(_mm_set_epi32(bc2 ? 0 : -1, int(p[2]), int(p[1]), int(p[0])), transpose);
    const __m256i table = _mm256_broadcastsi128_si256(table128);
    const __m256i codes = _mm256_set1_epi32(int(load_le32(c + 4)));
    uint8_t* dst = base + 16 * uint64_t(i);
    for (int h = 0; h < 2; ++h) {
      const __m256i idx = _mm256_and_si256(_mm256_srlv_epi32(codes, index_shift[h]), three);
      const __m256i offs = _mm256_or_si256(_mm256_shuffle_epi8(_mm256_slli_epi32(idx, 2), byte0), lane_bytes);
      __m256i v = _mm256_shuffle_epi8(table, offs);
      if (bc2) {
        const __m256i a4 =
            _mm256_and_si256(_mm256_srlv_epi32(_mm256_set1_epi32(int(load_le32(b + 4 * h))), alpha_shift), fifteen);
        v = _mm256_or_si256(v, _mm256_slli_epi32(_mm256_or_si256(a4, _mm256_slli_epi32(a4, 4)), 24));
      }
      store_rows(dst + uint64_t(2 * h) * row_bytes, row_bytes, v);
    }
  }
}

}  // namespace pvtc::detail
#else
namespace pvtc::detail {
void decode_strips_avx2(const StripJob&) { throw std::logic_error("decode_strips_avx2: not an x86-64 build"); }
void decode_channel_strips_avx2(const uint8_t*, uint32_t, const PackedPalettes&, bool, uint32_t, uint8_t*, uint64_t) {
  throw std::logic_error("decode_channel_strips_avx2: not an x86-64 build");
}
void decode_rgba_blocks_avx2(const uint8_t*, uint32_t, const PackedPalettes&, bool, Rgba8*, uint64_t) {
  throw std::logic_error("decode_rgba_blocks_avx2: not an x86-64 build");
}
}  // namespace pvtc::detail
#endif
