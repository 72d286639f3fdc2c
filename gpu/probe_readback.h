// The decode probes' instrument (s3tc, astc): a compressed GL_TEXTURE_2D_ARRAY made from blocks, every texel
// read back through both of the driver's paths, texelFetch in a fragment shader (into an RGBA8 target) and
// glGetTexImage (GL_RGBA, GL_UNSIGNED_BYTE).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gpu/gl.h"
#include "reference/texel.h"

namespace pvtc::gpu {

struct ArrayReadback {
  std::vector<reference::Texel> fetched, image;  // layer, then row, then column
};

ArrayReadback read_compressed_array(GLenum internal_format, uint32_t width, uint32_t height, uint32_t layers,
                                    std::span<const uint8_t> blocks);

}  // namespace pvtc::gpu
