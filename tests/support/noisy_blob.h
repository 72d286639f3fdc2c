// A smooth spherical blob plus uniform noise: test volumes that cross every part of a transfer function
// and every block mode, shared by the renderer tests (GL and reference alike).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/volume.h"

namespace pvtc::test {

struct BlobShape {
  double cx = 0.5, cy = 0.5, cz = 0.5;  // centre, in normalised volume coordinates
  double falloff = 1.6;                 // value 255·(1 − falloff·r) at distance r from the centre
  uint32_t noise = 40;                  // uniform noise of this many levels, centred on 0
};

// Deterministic for a seed (std::mt19937); values clamped to 0..255.
std::vector<uint8_t> noisy_blob(Extent3 e, uint32_t seed, const BlobShape& shape = {});

}  // namespace pvtc::test
