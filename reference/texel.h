// The texel and texture views every stage model works on: 8-bit channels, interleaved, described by a
// light view of a caller's buffer (in the manner of dEQP's ConstPixelBufferAccess), never owned here.
#pragma once

#include <array>
#include <cstdint>

namespace pvtc::reference {

// One filtered or fetched value, RGBA, 8 bits per channel. Missing channels read as GL does: (r, 0, 0, 255).
using Texel = std::array<uint8_t, 4>;

// Texel (i, j, k) of a 1D, 2D, 3D or 2D-array texture holding `channels` interleaved 8-bit channels per
// texel (1: R8, 4: RGBA8), x fastest, then y, then z (or the layer).
struct TextureView {
  const uint8_t* data = nullptr;
  uint32_t channels = 4;
  uint32_t width = 1, height = 1, depth = 1;

  Texel texel(uint32_t i, uint32_t j, uint32_t k) const {
    const uint8_t* p = data + ((uint64_t(k) * height + j) * width + i) * channels;
    Texel t{0, 0, 0, 255};
    for (uint32_t c = 0; c < channels && c < 4; ++c) t[c] = p[c];
    return t;
  }
};

// Wrap modes whose arithmetic is modelled (SPEC §7: CLAMP_TO_BORDER, GL_CLAMP and mirrored wrap take
// another path in llvmpipe and are deliberately absent).
enum class Wrap : uint8_t { ClampToEdge = 0, Repeat = 1 };

}  // namespace pvtc::reference
