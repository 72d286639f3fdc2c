// The ASTC encoder of the time-packed ASTC formats (issue 26): ARM's astcenc (libastcenc, the LDR profile)
// compresses a group's steps packed in the channels, R, G, B (A = 255) for 3 steps or R, G, B, A for 4.
// The payload (docs/container-format.md): 2D footprints, Z layers of ceil(X/w) * ceil(Y/h) 16-byte blocks,
// row-major; 3D footprints, ceil(Z/d) slabs of blocks; texels beyond the extent replicate the last column,
// row and (3D) layer, as the BC formats pad.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "codec/format.h"
#include "codec/quality.h"
#include "codec/volume.h"

namespace pvtc::astc {

// The astcenc effort the project's quality level maps to: fast -> ASTCENC_PRE_FAST, high ->
// ASTCENC_PRE_MEDIUM, max -> ASTCENC_PRE_THOROUGH (docs/codec.md).
float encoder_effort(Quality q);
std::string_view encoder_preset_name(Quality q);

// Encodes one group of the ASTC format `f`: `steps` holds steps_per_group(f) volumes of extent.voxels()
// bytes. Parallel over layers or slabs (TBB, one astcenc context per thread, reused); the same bytes for
// any thread count, since astcenc codes every block on its own. Throws std::invalid_argument for a format
// that is not ASTC, std::runtime_error naming astcenc's error if the library fails.
std::vector<uint8_t> encode_group(Format f, Quality q, Extent3 extent, std::span<const std::span<const uint8_t>> steps);

}  // namespace pvtc::astc
