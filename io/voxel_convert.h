// Widening stored voxels of any supported type and byte order to float, the one conversion every reader
// shares. Bytes are assembled explicitly (never a pointer cast), so unaligned buffers and either byte
// order work on any host.
#pragma once

#include <cstddef>
#include <cstdint>

#include "codec/volume.h"

namespace pvtc::io {

// Converts `count` voxels of `type` stored at `bytes` (big- or little-endian) to float.
// float64 values outside float's range become ±inf (callers that quantise reject them).
void convert_to_float(const uint8_t* bytes, VoxelType type, bool big_endian, size_t count, float* out);

// Whether this host stores multi-byte values little-endian (the byte order of in-memory buffers).
bool host_is_little_endian();

}  // namespace pvtc::io
