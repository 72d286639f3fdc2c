// Array-layer selection of a GL_TEXTURE_2D_ARRAY fetch (SPEC §7): llvmpipe rounds the layer
// coordinate half to even; the GL specification says floor(r + 0.5). They differ only at exact halves.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pvtc::reference {

// RNE(r) clamped to [0, layers − 1] (llvmpipe). layers >= 1.
inline uint32_t select_layer(float r, uint32_t layers) {
  if (std::isnan(r)) return 0;
  const float k = std::nearbyint(std::clamp(r, -1.0f, float(layers)));  // default rounding: to nearest even
  return uint32_t(std::clamp(k, 0.0f, float(layers - 1)));
}

// floor(r + 0.5) clamped (the GL 4.5 specification, §8.14.2); kept to show where drivers may differ.
inline uint32_t select_layer_gl_spec(float r, uint32_t layers) {
  if (std::isnan(r)) return 0;
  const float k = std::floor(std::clamp(r, -1.0f, float(layers)) + 0.5f);
  return uint32_t(std::clamp(k, 0.0f, float(layers - 1)));
}

}  // namespace pvtc::reference
