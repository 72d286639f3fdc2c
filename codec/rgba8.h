// One decoded texel, as the GPU samples it from an RGBA8, BC1 or BC2 texture.
#pragma once

#include <cstdint>

namespace pvtc {

struct Rgba8 {
  uint8_t r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

}  // namespace pvtc
