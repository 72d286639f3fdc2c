// The packet loop in AVX2: eight lanes in one register, hardware gathers. Everything below the target
// region's start is compiled for AVX2 (a target pragma, not -mavx2 for the file: the headers above it, whose
// inline functions other files share, keep the baseline), and has internal linkage but for the entry point,
// which renderer.cpp calls only where the CPU has AVX2. No FMA: every fp32 operation is rounded on its own.
#include "reference/packet_loop.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

namespace pvtc::reference {
namespace {

struct Lanes {
  using I = __m256i;
  using F = __m256;
  // RGBA of pixels (0, 1, 4, 5) and (2, 3, 6, 7) in 16-bit lanes (the byte unpacks' order within each half).
  struct Color {
    __m256i lo, hi;
  };

  static I set(int32_t x) { return _mm256_set1_epi32(x); }
  static F set(float x) { return _mm256_set1_ps(x); }
  static I lane_index() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
  static I load(const uint32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
  static I load(const int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
  static void store(int32_t* p, I x) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), x); }
  static I add(I a, I b) { return _mm256_add_epi32(a, b); }
  static I sub(I a, I b) { return _mm256_sub_epi32(a, b); }
  static F add(F a, F b) { return _mm256_add_ps(a, b); }
  static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
  static F to_float(I a) { return _mm256_cvtepi32_ps(a); }
  static I cvt_rne(F a) { return _mm256_cvtps_epi32(a); }
  static I band(I a, I b) { return _mm256_and_si256(a, b); }
  static I bor(I a, I b) { return _mm256_or_si256(a, b); }
  static I andnot(I a, I b) { return _mm256_andnot_si256(a, b); }  // ~a & b
  static I eq(I a, I b) { return _mm256_cmpeq_epi32(a, b); }
  static I gt(I a, I b) { return _mm256_cmpgt_epi32(a, b); }
  static I select(I m, I a, I b) { return _mm256_blendv_epi8(b, a, m); }
  static I clamp(I x, I lo, I hi) { return _mm256_min_epi32(_mm256_max_epi32(x, lo), hi); }
  template <int N>
  static I srai(I a) {
    return _mm256_srai_epi32(a, N);
  }
  template <int N>
  static I srli(I a) {
    return _mm256_srli_epi32(a, N);
  }
  template <int N>
  static I slli(I a) {
    return _mm256_slli_epi32(a, N);
  }
  static I srl(I a, uint32_t n) { return _mm256_srl_epi32(a, _mm_cvtsi32_si128(int32_t(n))); }
  static I mullo(I a, I b) { return _mm256_mullo_epi32(a, b); }
  static int movemask(I m) { return _mm256_movemask_ps(_mm256_castsi256_ps(m)); }
  static int32_t hmin(I x) {
    I m = _mm256_min_epi32(x, _mm256_permute2x128_si256(x, x, 1));
    m = _mm256_min_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(1, 0, 3, 2)));
    m = _mm256_min_epi32(m, _mm256_shuffle_epi32(m, _MM_SHUFFLE(2, 3, 0, 1)));
    return _mm256_cvtsi256_si32(m);
  }
  static I fetch_word(const uint8_t* base, I idx, int32_t limit) {
    const I at = _mm256_min_epi32(idx, _mm256_set1_epi32(limit));
    const I w = load8(base, at);
    return _mm256_srlv_epi32(w, _mm256_slli_epi32(_mm256_sub_epi32(idx, at), 3));
  }
  static int32_t word(const uint8_t* p) {
    int32_t w;
    std::memcpy(&w, p, 4);
    return w;
  }
  // Eight 32-bit loads at byte offsets `at`. On the AMD EPYC of docs/bench-oneshot.md, scalar loads beat
  // vpgatherdd by a fifth of the frame, and the offsets taken from the register beat a round trip through memory.
  static I load8(const uint8_t* base, I at) {
    const __m128i lo = _mm256_castsi256_si128(at), hi = _mm256_extracti128_si256(at, 1);
    const int64_t a01 = _mm_cvtsi128_si64(lo), a23 = _mm_extract_epi64(lo, 1), a45 = _mm_cvtsi128_si64(hi),
                  a67 = _mm_extract_epi64(hi, 1);
    __m128i x = _mm_cvtsi32_si128(word(base + uint32_t(a01)));
    x = _mm_insert_epi32(x, word(base + uint32_t(a01 >> 32)), 1);
    x = _mm_insert_epi32(x, word(base + uint32_t(a23)), 2);
    x = _mm_insert_epi32(x, word(base + uint32_t(a23 >> 32)), 3);
    __m128i y = _mm_cvtsi32_si128(word(base + uint32_t(a45)));
    y = _mm_insert_epi32(y, word(base + uint32_t(a45 >> 32)), 1);
    y = _mm_insert_epi32(y, word(base + uint32_t(a67)), 2);
    y = _mm_insert_epi32(y, word(base + uint32_t(a67 >> 32)), 3);
    return _mm256_inserti128_si256(_mm256_castsi128_si256(x), y, 1);
  }
  static I gather(const uint32_t* table, I idx) {
    return load8(reinterpret_cast<const uint8_t*>(table), _mm256_slli_epi32(idx, 2));
  }
  static I madd(I a, I b) { return _mm256_madd_epi16(a, b); }
  static Color clear() { return {_mm256_setzero_si256(), _mm256_setzero_si256()}; }
  // blend_over_lanes (fixed8_color.h) on four pixels.
  static __m256i over(__m256i s, __m256i d) {
    const __m256i a =
        _mm256_shufflehi_epi16(_mm256_shufflelo_epi16(s, _MM_SHUFFLE(3, 3, 3, 3)), _MM_SHUFFLE(3, 3, 3, 3));
    const __m256i p = _mm256_mullo_epi16(d, _mm256_sub_epi16(_mm256_set1_epi16(255), a));
    const __m256i m =
        _mm256_srli_epi16(_mm256_add_epi16(_mm256_add_epi16(p, _mm256_srli_epi16(p, 8)), _mm256_set1_epi16(128)), 8);
    return _mm256_min_epi16(_mm256_add_epi16(s, m), _mm256_set1_epi16(255));
  }
  static void blend(Color& d, I src) {
    const __m256i z = _mm256_setzero_si256();
    d.lo = over(_mm256_unpacklo_epi8(src, z), d.lo);
    d.hi = over(_mm256_unpackhi_epi8(src, z), d.hi);
  }
  static void store_pixels(const Color& c, uint8_t* out, uint32_t lanes) {
    const __m256i px = _mm256_packus_epi16(c.lo, c.hi);  // per half: the lo pixels, then the hi: 0–3, 4–7
    if (lanes == 8) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), px);
      return;
    }
    alignas(32) uint8_t bytes[32];
    _mm256_store_si256(reinterpret_cast<__m256i*>(bytes), px);
    std::memcpy(out, bytes, size_t(lanes) * 4);
  }
};

}  // namespace
}  // namespace pvtc::reference

#include "reference/packet_kernel.inc"

namespace pvtc::reference {
void render_packet_avx2(Format format, const PacketFrame& frame, Packet& packet) {
  packet_dispatch(format, frame, packet);
}
}  // namespace pvtc::reference

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#else

namespace pvtc::reference {
void render_packet_avx2(Format, const PacketFrame&, Packet&) {
  throw std::logic_error("render_packet_avx2: not an x86-64 build");
}
}  // namespace pvtc::reference

#endif
