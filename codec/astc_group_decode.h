// Whole-group decode of the ASTC formats (issue 26): every block through the project's ASTC decoder
// (codec/astc_decode.h) under one decode model, the steps read from the channels (R, G, B for 3 steps,
// R, G, B, A for 4) and the padding texels dropped. group_codec.h's decode_group_into calls it.
#pragma once

#include <cstdint>
#include <span>

#include "codec/astc_decode.h"
#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc::astc {

// `payload` holds group_bytes(f, extent) bytes and `out` steps_per_group(f) spans of extent.voxels() bytes
// (the caller checks both). Parallel over rows of blocks (TBB); the same bytes for any thread count.
void decode_group_into(Format f, Extent3 extent, std::span<const uint8_t> payload, Model model,
                       std::span<const std::span<uint8_t>> out);

// Step `channel` of the group at padded_extent(f, extent), padding texels kept (decode_group_channel()'s
// layout in codec/block_decode.h: the texture the reference samples); `out` holds padded voxels bytes.
void decode_group_channel(Format f, Extent3 extent, std::span<const uint8_t> payload, Model model, uint32_t channel,
                          std::span<uint8_t> out);

}  // namespace pvtc::astc
