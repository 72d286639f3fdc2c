// Coordinates that probe a filter where it is most likely to differ: random ones inside and outside
// [0, 1], the exact points where s · size · 256 is a half-integer (the rounding of the coordinate), and
// points next to them one ulp either side.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace pvtc::gpu {

// n coordinates for an axis of `size` texels, drawn from `rng`.
std::vector<float> probe_coordinates(uint32_t size, uint32_t n, std::mt19937_64& rng, float lo = -0.5f,
                                     float hi = 1.5f);

}  // namespace pvtc::gpu
