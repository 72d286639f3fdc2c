// The group decoders behind decode_group_into() and decode_group_texels(), one function per output
// shape, each for any DecodeKernel (codec/decode_kernel.h). Work is given as a range of block rows
// (row = z · blocks_y + j) so callers can split a group over threads; every row is independent.
#pragma once

#include <cstdint>

#include "codec/decode_kernel.h"
#include "codec/format.h"
#include "codec/packed_palette.h"
#include "codec/profile.h"
#include "codec/rgba8.h"
#include "codec/volume.h"

namespace pvtc {

// How E-PVTC texels are corrected on the way out (ccc.h); None for PVTC and for uncorrected E-PVTC.
enum class CccMode : uint8_t { None, Exact, Thesis };

// Block rows [row0, row1) of a PVTC (BC1) or E-PVTC (BC2) payload into three planar steps of extent e
// (padding texels dropped). k must be a concrete kernel that kernel_available() accepts.
void decode_planar_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, CccMode ccc,
                        uint8_t* const out[3], uint64_t row0, uint64_t row1);

// Block rows [row0, row1) into RGBA texels at padded_extent(f, e) (decode_group_texels' layout).
void decode_rgba_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, Rgba8* out,
                      uint64_t row0, uint64_t row1);

// Block rows [row0, row1) into one step (channel) of the texels at padded_extent(f, e): PVTC one byte a
// texel, E-PVTC two (the channel, then 17·a4) — decode_group_channel()'s layout.
void decode_channel_rows(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p, uint32_t channel,
                         uint8_t* out, uint64_t row0, uint64_t row1);
// Blocks [i0, i1) of block row `row` only, into the same layout (the rest of `out` is not written): the
// reference renderer's decode on demand. Throws std::invalid_argument for blocks outside the row.
void decode_channel_blocks(DecodeKernel k, Format f, Extent3 e, const uint8_t* payload, DecodeProfile p,
                           uint32_t channel, uint8_t* out, uint64_t row, uint32_t i0, uint32_t i1);

namespace detail {
// `strips` runs of four whole blocks of one block row, side by side (16 texels wide, 4 rows): blocks
// are read from `blocks` on, texel row r of the run goes to out[c] + r · stride (16 bytes).
struct StripJob {
  const uint8_t* blocks;
  uint32_t strips;
  uint8_t* out[3];
  uint64_t stride;
  const PackedPalettes* pal;
  bool bc2;
  CccMode ccc;
};
void decode_strips_sse2(const StripJob& job);
void decode_strips_avx2(const StripJob& job);  // only where the CPU has AVX2
// `count` whole blocks of one block row into RGBA texels: block i's row r at out + r · stride + 4i
// (stride in texels). AVX2 only.
// `strips` runs of four blocks into one channel (and for BC2 the interleaved 17·a4): texel row r of run s
// at out + (r · stride + 16 s) · (bc2 ? 2 : 1) bytes (stride in texels). AVX2 only.
void decode_channel_strips_avx2(const uint8_t* blocks, uint32_t strips, const PackedPalettes& pal, bool bc2,
                                uint32_t channel, uint8_t* out, uint64_t stride);
void decode_rgba_blocks_avx2(const uint8_t* blocks, uint32_t count, const PackedPalettes& pal, bool bc2, Rgba8* out,
                             uint64_t stride);
}  // namespace detail

}  // namespace pvtc
