// BC1/BC2 block decoders and whole-group texel decoding (SPEC §2), bit-exact for every decode profile.
// Blocks are read by assembling little-endian bytes, never by casting pointers. Thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "codec/decode_kernel.h"
#include "codec/format.h"
#include "codec/profile.h"
#include "codec/rgba8.h"
#include "codec/volume.h"

namespace pvtc {

// The 16 texels (i = 4·row + col) of an 8-byte BC1 block; alpha is 255 (GL RGB DXT1: black is opaque).
void decode_bc1_block(const uint8_t* block8, DecodeProfile p, Rgba8 out[16]);
// The 16 texels of a 16-byte BC2 block: colour always in 4-colour mode, a8 = 17·a4.
void decode_bc2_block(const uint8_t* block16, DecodeProfile p, Rgba8 out[16]);

// The texels of one group payload at padded_extent(f, extent), x fastest, then y, then z: what the GPU
// samples. Raw: r = voxel, g = b = 0, a = 255. Parallel over block rows (TBB); throws std::invalid_argument
// if the payload is not group_bytes(f, extent) long.
std::vector<Rgba8> decode_group_texels(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p);
// The same with a chosen implementation (codec/decode_kernel.h); every kernel gives the same texels.
std::vector<Rgba8> decode_group_texels(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p,
                                       DecodeKernel kernel);

// One step (channel 0..2) of a group's texels at padded_extent(f, extent), x fastest, what the reference
// renderer samples: PVTC one byte a texel, E-PVTC two (the channel, then the alpha 17·a4, uncorrected).
// The bytes of decode_group_texels()' channel and alpha without the RGBA texels in between. `out` holds
// padded_extent(f, extent).voxels() · (1 or 2) bytes. Throws std::invalid_argument on a size mismatch,
// a channel past 2 or a raw group. Parallel over block rows (TBB).
void decode_group_channel(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p, uint32_t channel,
                          std::span<uint8_t> out, DecodeKernel kernel = DecodeKernel::Best);

}  // namespace pvtc
