// The packet loop on the x86-64 baseline: eight lanes as two SSE2 registers; what SSE2 lacks (32-bit
// multiplies, min and max, gathers, variable shifts) is built from what it has, or done lane by lane.
#include "reference/packet_loop.h"

#include <climits>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>

namespace pvtc::reference {
namespace {

struct Lanes {
  struct I {
    __m128i lo, hi;  // lanes 0–3, 4–7
  };
  struct F {
    __m128 lo, hi;
  };
  // RGBA of pixels (0, 1), (2, 3), (4, 5), (6, 7) in 16-bit lanes.
  struct Color {
    __m128i q[4];
  };

  static I set(int32_t x) { return {_mm_set1_epi32(x), _mm_set1_epi32(x)}; }
  static F set(float x) { return {_mm_set1_ps(x), _mm_set1_ps(x)}; }
  static I lane_index() { return {_mm_setr_epi32(0, 1, 2, 3), _mm_setr_epi32(4, 5, 6, 7)}; }
  static I load(const uint32_t* p) { return load(reinterpret_cast<const int32_t*>(p)); }
  static I load(const int32_t* p) {
    return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)),
            _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 4))};
  }
  static void store(int32_t* p, I x) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), x.lo);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4), x.hi);
  }
  static I add(I a, I b) { return {_mm_add_epi32(a.lo, b.lo), _mm_add_epi32(a.hi, b.hi)}; }
  static I sub(I a, I b) { return {_mm_sub_epi32(a.lo, b.lo), _mm_sub_epi32(a.hi, b.hi)}; }
  static F add(F a, F b) { return {_mm_add_ps(a.lo, b.lo), _mm_add_ps(a.hi, b.hi)}; }
  static F mul(F a, F b) { return {_mm_mul_ps(a.lo, b.lo), _mm_mul_ps(a.hi, b.hi)}; }
  static F to_float(I a) { return {_mm_cvtepi32_ps(a.lo), _mm_cvtepi32_ps(a.hi)}; }
  static I cvt_rne(F a) { return {_mm_cvtps_epi32(a.lo), _mm_cvtps_epi32(a.hi)}; }
  static I band(I a, I b) { return {_mm_and_si128(a.lo, b.lo), _mm_and_si128(a.hi, b.hi)}; }
  static I bor(I a, I b) { return {_mm_or_si128(a.lo, b.lo), _mm_or_si128(a.hi, b.hi)}; }
  static I andnot(I a, I b) { return {_mm_andnot_si128(a.lo, b.lo), _mm_andnot_si128(a.hi, b.hi)}; }  // ~a & b
  static I eq(I a, I b) { return {_mm_cmpeq_epi32(a.lo, b.lo), _mm_cmpeq_epi32(a.hi, b.hi)}; }
  static I gt(I a, I b) { return {_mm_cmpgt_epi32(a.lo, b.lo), _mm_cmpgt_epi32(a.hi, b.hi)}; }
  static __m128i select(__m128i m, __m128i a, __m128i b) {
    return _mm_or_si128(_mm_and_si128(m, a), _mm_andnot_si128(m, b));
  }
  static I select(I m, I a, I b) { return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)}; }
  static I clamp(I x, I lo, I hi) {
    const I below = select(gt(lo, x), lo, x);
    return select(gt(below, hi), hi, below);
  }
  template <int N>
  static I srai(I a) {
    return {_mm_srai_epi32(a.lo, N), _mm_srai_epi32(a.hi, N)};
  }
  template <int N>
  static I srli(I a) {
    return {_mm_srli_epi32(a.lo, N), _mm_srli_epi32(a.hi, N)};
  }
  template <int N>
  static I slli(I a) {
    return {_mm_slli_epi32(a.lo, N), _mm_slli_epi32(a.hi, N)};
  }
  static I srl(I a, uint32_t n) {
    const __m128i c = _mm_cvtsi32_si128(int32_t(n));
    return {_mm_srl_epi32(a.lo, c), _mm_srl_epi32(a.hi, c)};
  }
  // The low 32 bits of the products (operands below 2^31).
  static __m128i mullo(__m128i a, __m128i b) {
    const __m128i even = _mm_mul_epu32(a, b), odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                              _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
  }
  static I mullo(I a, I b) { return {mullo(a.lo, b.lo), mullo(a.hi, b.hi)}; }
  static int movemask(I m) {
    return _mm_movemask_ps(_mm_castsi128_ps(m.lo)) | (_mm_movemask_ps(_mm_castsi128_ps(m.hi)) << 4);
  }
  static int32_t hmin(I x) {
    alignas(16) int32_t v[8];
    store(v, x);
    int32_t m = v[0];
    for (int i = 1; i < 8; ++i) m = v[i] < m ? v[i] : m;
    return m;
  }
  static I fetch_word(const uint8_t* base, I idx, int32_t limit) {
    alignas(16) int32_t at[8];
    store(at, idx);
    for (int i = 0; i < 8; ++i) {
      const int32_t a = at[i] < limit ? at[i] : limit;
      uint32_t w;
      std::memcpy(&w, base + a, 4);
      at[i] = int32_t(w >> (8 * (at[i] - a)));
    }
    return load(at);
  }
  static I gather(const uint32_t* table, I idx) {
    alignas(16) int32_t at[8];
    store(at, idx);
    for (int i = 0; i < 8; ++i) at[i] = int32_t(table[at[i]]);
    return load(at);
  }
  static I madd(I a, I b) { return {_mm_madd_epi16(a.lo, b.lo), _mm_madd_epi16(a.hi, b.hi)}; }
  static Color clear() {
    return {{_mm_setzero_si128(), _mm_setzero_si128(), _mm_setzero_si128(), _mm_setzero_si128()}};
  }
  // blend_over_lanes (fixed8_color.h) on two pixels.
  static __m128i over(__m128i s, __m128i d) {
    const __m128i a = _mm_shufflehi_epi16(_mm_shufflelo_epi16(s, _MM_SHUFFLE(3, 3, 3, 3)), _MM_SHUFFLE(3, 3, 3, 3));
    const __m128i p = _mm_mullo_epi16(d, _mm_sub_epi16(_mm_set1_epi16(255), a));
    const __m128i m = _mm_srli_epi16(_mm_add_epi16(_mm_add_epi16(p, _mm_srli_epi16(p, 8)), _mm_set1_epi16(128)), 8);
    return _mm_min_epi16(_mm_add_epi16(s, m), _mm_set1_epi16(255));
  }
  static void blend(Color& d, I src) {
    const __m128i z = _mm_setzero_si128();
    d.q[0] = over(_mm_unpacklo_epi8(src.lo, z), d.q[0]);
    d.q[1] = over(_mm_unpackhi_epi8(src.lo, z), d.q[1]);
    d.q[2] = over(_mm_unpacklo_epi8(src.hi, z), d.q[2]);
    d.q[3] = over(_mm_unpackhi_epi8(src.hi, z), d.q[3]);
  }
  static void store_pixels(const Color& c, uint8_t* out, uint32_t lanes) {
    alignas(16) uint8_t px[32];
    _mm_store_si128(reinterpret_cast<__m128i*>(px), _mm_packus_epi16(c.q[0], c.q[1]));
    _mm_store_si128(reinterpret_cast<__m128i*>(px + 16), _mm_packus_epi16(c.q[2], c.q[3]));
    std::memcpy(out, px, size_t(lanes) * 4);
  }
};

}  // namespace
}  // namespace pvtc::reference

#include "reference/packet_kernel.inc"

namespace pvtc::reference {
void render_packet_sse2(Format format, const PacketFrame& frame, Packet& packet) {
  packet_dispatch(format, frame, packet);
}
}  // namespace pvtc::reference

#else

namespace pvtc::reference {
void render_packet_sse2(Format, const PacketFrame&, Packet&) {
  throw std::logic_error("render_packet_sse2: not an SSE2 build");
}
}  // namespace pvtc::reference

#endif
