#include "codec/fast_decode.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "codec/block_decode.h"
#include "codec/ccc.h"
#include "util/cpu.h"
#include "util/endian.h"
#include "util/name_table.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pvtc {

namespace {
constexpr NameEntry<DecodeKernel> kKernelNames[] = {
    {DecodeKernel::Best, "best"}, {DecodeKernel::Plain, "plain"}, {DecodeKernel::Table, "table"},
    {DecodeKernel::Sse2, "sse2"}, {DecodeKernel::Avx2, "avx2"},
};
}  // namespace

std::string_view to_string(DecodeKernel k) { return name_in(kKernelNames, k, "unknown"); }

std::optional<DecodeKernel> parse_decode_kernel(std::string_view name) { return value_in(kKernelNames, name); }

bool kernel_available(DecodeKernel k) {
  switch (k) {
    case DecodeKernel::Best:
    case DecodeKernel::Plain:
    case DecodeKernel::Table:
      return true;
#if defined(__SSE2__)
    case DecodeKernel::Sse2:
      return true;
    case DecodeKernel::Avx2:
      return cpu_has_avx2();
#else
    case DecodeKernel::Sse2:
    case DecodeKernel::Avx2:
      return false;
#endif
  }
  return false;
}

DecodeKernel resolve_kernel(DecodeKernel k) {
  if (k != DecodeKernel::Best) return k;
  if (kernel_available(DecodeKernel::Avx2)) return DecodeKernel::Avx2;
  if (kernel_available(DecodeKernel::Sse2)) return DecodeKernel::Sse2;
  return DecodeKernel::Table;
}

std::span<const DecodeKernel> available_kernels() {
  static const auto list = [] {
    std::vector<DecodeKernel> v;
    for (DecodeKernel k : {DecodeKernel::Plain, DecodeKernel::Table, DecodeKernel::Sse2, DecodeKernel::Avx2})
      if (kernel_available(k)) v.push_back(k);
    return v;
  }();
  return list;
}

namespace {

CccFormula formula_of(CccMode m) { return m == CccMode::Thesis ? CccFormula::Thesis : CccFormula::Exact; }

// The model: one block through the block decoders, corrected texel by texel.
void plain_block(const uint8_t* b, bool bc2, DecodeProfile p, CccMode ccc, uint8_t* const o[3], uint64_t v0,
                 uint32_t stride, uint32_t rows, uint32_t cols) {
  Rgba8 t[16];
  bc2 ? decode_bc2_block(b, p, t) : decode_bc1_block(b, p, t);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) {
      const Rgba8& x = t[4 * r + c];
      const uint64_t v = v0 + uint64_t(r) * stride + c;
      if (ccc != CccMode::None) {
        const int k = x.a / 17;
        o[0][v] = ccc_correct8(formula_of(ccc), x.r, k);
        o[1][v] = ccc_correct8(formula_of(ccc), x.g, k);
        o[2][v] = ccc_correct8(formula_of(ccc), x.b, k);
      } else {
        o[0][v] = x.r, o[1][v] = x.g, o[2][v] = x.b;
      }
    }
}

// Palette once per block from the packed tables, each texel's entry by a shift.
void table_block(const uint8_t* b, bool bc2, const PackedPalettes& t, CccMode ccc, uint8_t* const o[3], uint64_t v0,
                 uint32_t stride, uint32_t rows, uint32_t cols) {
  const uint8_t* colour = bc2 ? b + 8 : b;
  uint32_t pal[3];
  block_palettes(t, load_le32(colour), bc2, pal);
  const uint32_t codes = load_le32(colour + 4);
  const uint64_t alpha = bc2 ? load_le64(b) : 0;
  const CccFormula f = formula_of(ccc);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) {
      const uint32_t i = 4 * r + c;
      const uint32_t shift = 8 * ((codes >> (2 * i)) & 3);
      const int k = int((alpha >> (4 * i)) & 15);
      const uint64_t v = v0 + uint64_t(r) * stride + c;
      for (int ch = 0; ch < 3; ++ch) {
        const uint8_t x = uint8_t(pal[ch] >> shift);
        o[ch][v] = ccc == CccMode::None ? x : ccc_correct8(f, x, k);
      }
    }
}

void table_block_rgba(const uint8_t* b, bool bc2, const PackedPalettes& t, Rgba8* out, uint32_t stride) {
  const uint8_t* colour = bc2 ? b + 8 : b;
  uint32_t pal[3];
  block_palettes(t, load_le32(colour), bc2, pal);
  Rgba8 entries[4];
  for (int e = 0; e < 4; ++e)
    entries[e] = {uint8_t(pal[0] >> (8 * e)), uint8_t(pal[1] >> (8 * e)), uint8_t(pal[2] >> (8 * e)), 255};
  const uint32_t codes = load_le32(colour + 4);
  const uint64_t alpha = bc2 ? load_le64(b) : 0;
  for (uint32_t r = 0; r < 4; ++r)
    for (uint32_t c = 0; c < 4; ++c) {
      const uint32_t i = 4 * r + c;
      Rgba8 x = entries[(codes >> (2 * i)) & 3];
      if (bc2) x.a = uint8_t(17 * ((alpha >> (4 * i)) & 15));
      out[uint64_t(r) * stride + c] = x;
    }
}

// One channel of a block (and for BC2 its 17·a4 after each value) at out, rows `stride` texels apart.
void table_block_channel(const uint8_t* b, bool bc2, const PackedPalettes& t, uint32_t ch, uint8_t* out,
                         uint64_t stride) {
  const uint8_t* colour = bc2 ? b + 8 : b;
  uint32_t pal[3];
  block_palettes(t, load_le32(colour), bc2, pal);
  const uint32_t codes = load_le32(colour + 4);
  const uint64_t alpha = bc2 ? load_le64(b) : 0;
  const uint32_t n = bc2 ? 2 : 1;
  for (uint32_t r = 0; r < 4; ++r)
    for (uint32_t c = 0; c < 4; ++c) {
      const uint32_t i = 4 * r + c;
      uint8_t* dst = out + (uint64_t(r) * stride + c) * n;
      dst[0] = uint8_t(pal[ch] >> (8 * ((codes >> (2 * i)) & 3)));
      if (bc2) dst[1] = uint8_t(17 * ((alpha >> (4 * i)) & 15));
    }
}

}  // namespace

void decode_planar_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, CccMode ccc,
                        uint8_t* const out[3], uint64_t row0, uint64_t row1) {
  if (f == Format::Raw || !kernel_available(k) || k == DecodeKernel::Best)
    throw std::invalid_argument("decode_planar_rows: kernel " + std::string(to_string(k)) + " for " +
                                std::string(to_string(f)));
  const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
  const uint32_t bb = format_info(f).block_bytes;
  const bool bc2 = f == Format::EPVTC;
  if (!bc2) ccc = CccMode::None;
  const PackedPalettes& t = packed_palettes(p);
  const uint64_t plane = uint64_t(e.x) * e.y;
  for (uint64_t row = row0; row < row1; ++row) {
    const uint32_t z = uint32_t(row / by), j = uint32_t(row % by);
    const uint8_t* blocks = payload + row * bx * bb;
    const uint32_t rows = std::min(4u, e.y - 4 * j);
    const uint64_t base = z * plane + uint64_t(4 * j) * e.x;
    uint32_t i = 0;
    if (rows == 4 && (k == DecodeKernel::Sse2 || k == DecodeKernel::Avx2)) {
      detail::StripJob job{blocks, (e.x / 4) / 4, {out[0] + base, out[1] + base, out[2] + base}, e.x, &t, bc2, ccc};
      k == DecodeKernel::Avx2 ? detail::decode_strips_avx2(job) : detail::decode_strips_sse2(job);
      i = 4 * job.strips;
    }
    for (; i < bx; ++i) {
      const uint32_t cols = std::min(4u, e.x - 4 * i);
      if (k == DecodeKernel::Plain)
        plain_block(blocks + uint64_t(i) * bb, bc2, p, ccc, out, base + 4 * i, e.x, rows, cols);
      else
        table_block(blocks + uint64_t(i) * bb, bc2, t, ccc, out, base + 4 * i, e.x, rows, cols);
    }
  }
}

void decode_rgba_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, Rgba8* out,
                      uint64_t row0, uint64_t row1) {
  if (f == Format::Raw || !kernel_available(k) || k == DecodeKernel::Best)
    throw std::invalid_argument("decode_rgba_rows: kernel " + std::string(to_string(k)) + " for " +
                                std::string(to_string(f)));
  const Extent3 pe = padded_extent(f, e);
  const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
  const uint32_t bb = format_info(f).block_bytes;
  const bool bc2 = f == Format::EPVTC;
  const PackedPalettes& t = packed_palettes(p);
  for (uint64_t row = row0; row < row1; ++row) {
    const uint32_t z = uint32_t(row / by), j = uint32_t(row % by);
    const uint8_t* blocks = payload + row * bx * bb;
    Rgba8* dst = out + pe.index(0, 4 * j, z);
    if (k == DecodeKernel::Avx2) {
      detail::decode_rgba_blocks_avx2(blocks, bx, t, bc2, dst, pe.x);
      continue;
    }
    for (uint32_t i = 0; i < bx; ++i) {
      const uint8_t* b = blocks + uint64_t(i) * bb;
      if (k == DecodeKernel::Plain) {
        Rgba8 tex[16];
        bc2 ? decode_bc2_block(b, p, tex) : decode_bc1_block(b, p, tex);
        for (uint32_t r = 0; r < 4; ++r)
          for (uint32_t c = 0; c < 4; ++c) dst[uint64_t(r) * pe.x + 4 * i + c] = tex[4 * r + c];
      } else {
        // SSE2 has no byte shuffle to look the palette up with: it shares the table kernel here.
        table_block_rgba(b, bc2, t, dst + 4 * i, pe.x);
      }
    }
  }
}

namespace {
// Blocks [i0, i1) of block row `row` into one step of the texels (decode_channel_rows' layout).
void channel_span(DecodeKernel k, Format f, Extent3 pe, uint32_t bx, uint32_t by, const uint8_t* payload,
                  DecodeProfile p, const PackedPalettes& t, uint32_t channel, uint8_t* out, uint64_t row, uint32_t i0,
                  uint32_t i1) {
  const uint32_t bb = format_info(f).block_bytes;
  const bool bc2 = f == Format::EPVTC;
  const uint32_t n = bc2 ? 2 : 1;
  const uint32_t z = uint32_t(row / by), j = uint32_t(row % by);
  const uint8_t* blocks = payload + row * bx * bb;
  uint8_t* dst = out + pe.index(0, 4 * j, z) * n;
  uint32_t i = i0;
  if (k == DecodeKernel::Avx2) {
    const uint32_t strips = (i1 - i0) / 4;
    detail::decode_channel_strips_avx2(blocks + uint64_t(i0) * bb, strips, t, bc2, channel, dst + uint64_t(4 * i0) * n,
                                       pe.x);
    i = i0 + 4 * strips;
  }
  for (; i < i1; ++i) {
    const uint8_t* b = blocks + uint64_t(i) * bb;
    if (k == DecodeKernel::Plain) {
      Rgba8 tex[16];
      bc2 ? decode_bc2_block(b, p, tex) : decode_bc1_block(b, p, tex);
      for (uint32_t r = 0; r < 4; ++r)
        for (uint32_t c = 0; c < 4; ++c) {
          const Rgba8& x = tex[4 * r + c];
          uint8_t* d = dst + (uint64_t(r) * pe.x + 4 * i + c) * n;
          d[0] = channel == 0 ? x.r : channel == 1 ? x.g : x.b;
          if (bc2) d[1] = x.a;
        }
    } else {
      table_block_channel(b, bc2, t, channel, dst + uint64_t(4 * i) * n, pe.x);
    }
  }
}

void check_channel_args(const char* what, DecodeKernel k, Format f, uint32_t channel) {
  if (f == Format::Raw || !kernel_available(k) || k == DecodeKernel::Best || channel > 2)
    throw std::invalid_argument(std::string(what) + ": kernel " + std::string(to_string(k)) + " for " +
                                std::string(to_string(f)) + ", channel " + std::to_string(channel));
}
}  // namespace

void decode_channel_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, uint32_t channel,
                         uint8_t* out, uint64_t row0, uint64_t row1) {
  check_channel_args("decode_channel_rows", k, f, channel);
  const PackedPalettes& t = packed_palettes(p);
  const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
  for (uint64_t row = row0; row < row1; ++row)
    channel_span(k, f, padded_extent(f, e), bx, by, payload, p, t, channel, out, row, 0, bx);
}

void decode_channel_blocks(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p,
                           uint32_t channel, uint8_t* out, uint64_t row, uint32_t i0, uint32_t i1) {
  check_channel_args("decode_channel_blocks", k, f, channel);
  const uint32_t bx = blocks_x(f, e), by = blocks_y(f, e);
  if (i0 > i1 || i1 > bx || row >= uint64_t(by) * e.z)
    throw std::invalid_argument("decode_channel_blocks: blocks " + std::to_string(i0) + ".." + std::to_string(i1) +
                                " of row " + std::to_string(row));
  channel_span(k, f, padded_extent(f, e), bx, by, payload, p, packed_palettes(p), channel, out, row, i0, i1);
}

#if defined(__SSE2__)
namespace detail {
namespace {
// The 2-bit indices of texel row r of four blocks (codes: one block's 32-bit index word per lane), one
// byte per texel: lane q's bytes are block q's texels 4r..4r+3. Spread by shifts within each lane:
// b = row byte; (b | b << 12) & 0x000F000F moves indices 2, 3 to bits 16..19; (x | x << 6) & 0x03030303
// moves indices 1 and 3 up to bits 8 and 24.
inline __m128i row_indices_sse2(__m128i codes, int r) {
  const __m128i b = _mm_and_si128(_mm_srli_epi32(codes, 8 * r), _mm_set1_epi32(0xFF));
  const __m128i x = _mm_and_si128(_mm_or_si128(b, _mm_slli_epi32(b, 12)), _mm_set1_epi32(0x000F000F));
  return _mm_and_si128(_mm_or_si128(x, _mm_slli_epi32(x, 6)), _mm_set1_epi32(0x03030303));
}

// The 4-bit codes of texel row r (0 or 1 of the half `alpha`: two rows of 16 bits per lane), one byte each.
inline __m128i row_codes_sse2(__m128i alpha, int r) {
  const __m128i w = _mm_and_si128(_mm_srli_epi32(alpha, 16 * r), _mm_set1_epi32(0xFFFF));
  const __m128i x = _mm_and_si128(_mm_or_si128(w, _mm_slli_epi32(w, 8)), _mm_set1_epi32(0x00FF00FF));
  return _mm_and_si128(_mm_or_si128(x, _mm_slli_epi32(x, 4)), _mm_set1_epi32(0x0F0F0F0F));
}

// Byte 0 of each lane copied to all four bytes of the lane.
inline __m128i spread_byte0(__m128i x) {
  x = _mm_or_si128(x, _mm_slli_epi32(x, 8));
  return _mm_or_si128(x, _mm_slli_epi32(x, 16));
}
}  // namespace

// Corrected = clamp(v + offset(k)): offset(k) = k - 7 (exact) or k + [k >= 8] - 7 (thesis, ccc.h), applied
// as a saturating add of max(offset, 0) and a saturating subtract of max(-offset, 0) = max(7 - k, 0).
void decode_strips_sse2(const StripJob& job) {
  const uint32_t bb = job.bc2 ? 16 : 8, co = job.bc2 ? 8 : 0;
  const __m128i one = _mm_set1_epi8(1), two = _mm_set1_epi8(2), three = _mm_set1_epi8(3);
  const __m128i seven = _mm_set1_epi8(7), m8 = _mm_set1_epi32(0xFF);
  for (uint32_t s = 0; s < job.strips; ++s) {
    const uint8_t* b = job.blocks + uint64_t(s) * 4 * bb;
    uint32_t pal[4][3], codes[4], alo[4] = {}, ahi[4] = {};
    for (int q = 0; q < 4; ++q) {
      const uint8_t* c = b + q * bb + co;
      block_palettes(*job.pal, load_le32(c), job.bc2, pal[q]);
      codes[q] = load_le32(c + 4);
      if (job.bc2) alo[q] = load_le32(b + q * bb), ahi[q] = load_le32(b + q * bb + 4);
    }
    const __m128i C = _mm_set_epi32(int(codes[3]), int(codes[2]), int(codes[1]), int(codes[0]));
    __m128i e0[3], d1[3], d2[3], d3[3];
    for (int ch = 0; ch < 3; ++ch) {
      const __m128i w = _mm_set_epi32(int(pal[3][ch]), int(pal[2][ch]), int(pal[1][ch]), int(pal[0][ch]));
      e0[ch] = spread_byte0(_mm_and_si128(w, m8));
      d1[ch] = _mm_xor_si128(e0[ch], spread_byte0(_mm_and_si128(_mm_srli_epi32(w, 8), m8)));
      d2[ch] = _mm_xor_si128(e0[ch], spread_byte0(_mm_and_si128(_mm_srli_epi32(w, 16), m8)));
      d3[ch] = _mm_xor_si128(e0[ch], spread_byte0(_mm_srli_epi32(w, 24)));
    }
    const __m128i A[2] = {_mm_set_epi32(int(alo[3]), int(alo[2]), int(alo[1]), int(alo[0])),
                          _mm_set_epi32(int(ahi[3]), int(ahi[2]), int(ahi[1]), int(ahi[0]))};
    for (int r = 0; r < 4; ++r) {
      const __m128i idx = row_indices_sse2(C, r);
      const __m128i m1 = _mm_cmpeq_epi8(idx, one), m2 = _mm_cmpeq_epi8(idx, two), m3 = _mm_cmpeq_epi8(idx, three);
      __m128i pos = _mm_setzero_si128(), neg = _mm_setzero_si128();
      if (job.ccc != CccMode::None) {
        const __m128i k = row_codes_sse2(A[r / 2], r % 2);
        __m128i kp = k;
        if (job.ccc == CccMode::Thesis) kp = _mm_add_epi8(k, _mm_and_si128(_mm_srli_epi16(k, 3), one));
        pos = _mm_subs_epu8(kp, seven);
        neg = _mm_subs_epu8(seven, k);
      }
      for (int ch = 0; ch < 3; ++ch) {
        __m128i v = _mm_xor_si128(e0[ch], _mm_and_si128(m1, d1[ch]));
        v = _mm_xor_si128(v, _mm_and_si128(m2, d2[ch]));
        v = _mm_xor_si128(v, _mm_and_si128(m3, d3[ch]));
        if (job.ccc != CccMode::None) v = _mm_subs_epu8(_mm_adds_epu8(v, pos), neg);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(job.out[ch] + uint64_t(s) * 16 + uint64_t(r) * job.stride), v);
      }
    }
  }
}
}  // namespace detail
#else
namespace detail {
void decode_strips_sse2(const StripJob&) { throw std::logic_error("decode_strips_sse2 without SSE2"); }
}  // namespace detail
#endif

}  // namespace pvtc
