// Counting over RGBA8 frames, for the tests that hold GL frames to reference frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pvtc::gpu::test {

// Bytes that differ between two frames of the same size.
inline size_t differing_bytes(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

// Pixels with non-zero alpha: a frame that shows something.
inline size_t visible_pixels(const std::vector<uint8_t>& rgba) {
  size_t n = 0;
  for (size_t i = 3; i < rgba.size(); i += 4) n += rgba[i] != 0;
  return n;
}

}  // namespace pvtc::gpu::test
