// Which partition of a 2–4 partition ASTC block a texel belongs to: the specification's partition hash
// (Khronos Data Format Specification, ASTC "Partition Pattern Generation"), for 2D and 3D footprints.
#pragma once

#include <cstdint>

namespace pvtc::astc {

// The partition (0..count−1) of texel (x, y, z) for partition index `seed` (10 bits) in a block of
// `count` partitions; `small_block`: the footprint has fewer than 31 texels (the hash then doubles the
// coordinates).
uint32_t partition_of(uint32_t seed, uint32_t count, uint32_t x, uint32_t y, uint32_t z, bool small_block);

}  // namespace pvtc::astc
