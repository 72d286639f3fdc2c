#include "gpu/probe_inputs.h"

#include <cmath>

namespace pvtc::gpu {

std::vector<float> probe_coordinates(uint32_t size, uint32_t n, std::mt19937_64& rng, float lo, float hi) {
  std::uniform_real_distribution<float> uniform(lo, hi);
  std::uniform_int_distribution<int> pick(0, 3);
  const double scale = double(size) * 256.0;
  std::uniform_int_distribution<int64_t> step(int64_t(std::floor(lo * scale)), int64_t(std::ceil(hi * scale)));
  std::vector<float> out;
  out.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    switch (pick(rng)) {
      case 0:
      case 1:
        out.push_back(uniform(rng));
        break;
      case 2:
        out.push_back(float((double(step(rng)) + 0.5) / scale));
        break;  // s · size · 256 near k + 1/2
      default: {
        const float s = float((double(step(rng)) + 0.5) / scale);
        out.push_back(std::nextafter(s, (i & 1) ? 2.0f * hi : 2.0f * lo - 1.0f));
      }
    }
  }
  return out;
}

}  // namespace pvtc::gpu
