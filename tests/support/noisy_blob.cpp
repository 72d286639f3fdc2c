#include "tests/support/noisy_blob.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace pvtc::test {

std::vector<uint8_t> noisy_blob(Extent3 e, uint32_t seed, const BlobShape& s) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(e.voxels());
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x) {
        const double dx = (x + 0.5) / e.x - s.cx, dy = (y + 0.5) / e.y - s.cy, dz = (z + 0.5) / e.z - s.cz;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        const int noise = int(rng() % s.noise) - int(s.noise / 2);
        v[e.index(x, y, z)] = uint8_t(std::clamp(255.0 * (1.0 - s.falloff * r) + noise, 0.0, 255.0));
      }
  return v;
}

}  // namespace pvtc::test
