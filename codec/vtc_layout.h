// The second block layout of SPEC §4: NV_texture_compression_vtc's order for a compressed GL_TEXTURE_3D.
// The container and the 2D-array path store a group as Z layers of 4×4 blocks, row-major within a layer
// (Layout::BlockArray). VTC stores 4×4×4 bricks instead: the brick at block (bx, by) of layers z0..z0+3 is
// the four 2D blocks of those layers back to back, bricks row-major within a brick layer, brick layers in z.
// When Z is not a multiple of 4 the last brick layer is as deep as the remaining layers (1, 2 or 3 blocks
// per brick). Both layouts hold the same blocks, so converting is a permutation of whole blocks.
#pragma once

#include <cstdint>
#include <span>

#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc {

// Depth in layers of the brick layer that starts at layer z0 (a multiple of 4) of a Z-layer group.
inline uint32_t vtc_brick_depth(uint32_t z0, uint32_t z) { return z - z0 < 4 ? z - z0 : 4; }

// Index, in the VTC order, of the block at (bx, by) of layer z, for a group of extent e (PVTC or E-PVTC).
uint64_t vtc_block_index(Format f, Extent3 e, uint32_t bx, uint32_t by, uint32_t z);

// Re-tiles one group payload between the two layouts. Both spans hold group_bytes(f, e) bytes and must
// not overlap; std::invalid_argument for raw groups or wrong sizes.
void block_array_to_vtc(Format f, Extent3 e, std::span<const uint8_t> block_array, std::span<uint8_t> vtc);
void vtc_to_block_array(Format f, Extent3 e, std::span<const uint8_t> vtc, std::span<uint8_t> block_array);

}  // namespace pvtc
