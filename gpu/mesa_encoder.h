// Mesa's own S3TC encoder as a benchmark peer: an RGBA8 image uploaded with glTexImage3D to a
// GL_COMPRESSED_RGB_S3TC_DXT1_EXT / GL_COMPRESSED_RGBA_S3TC_DXT3_EXT internal format is compressed by the
// driver (on llvmpipe: Mesa's util/format S3TC packers), and read back with glGetCompressedTextureImage.
// Needs a current GlContext with GL_EXT_texture_compression_s3tc; not thread-safe (one GL context).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "codec/format.h"
#include "codec/volume.h"
#include "gpu/context.h"

namespace pvtc::gpu {

// `rgba` holds extent.voxels() RGBA8 texels, x fastest, then y, then z. Format::PVTC gives DXT1 (RGB),
// Format::EPVTC DXT3. The result is a group payload in Layout::BlockArray: z layers of blocks, row-major,
// group_bytes(format, extent) long; x and y are first padded to whole blocks by replicating the last
// column and row, as the project's encoder does. Throws UnsupportedError if the driver lacks S3TC or
// stores the texture uncompressed, std::invalid_argument on a size mismatch or Format::Raw.
std::vector<uint8_t> mesa_encode_blocks(GlContext& ctx, Format format, Extent3 extent, std::span<const uint8_t> rgba);

// The RGBA8 texels of one PVTC/E-PVTC group: step c of `steps` in channel c (R, G, B), alpha `alpha`.
std::vector<uint8_t> interleave_steps(Extent3 extent, std::span<const std::span<const uint8_t>> steps,
                                      uint8_t alpha = 255);

}  // namespace pvtc::gpu
