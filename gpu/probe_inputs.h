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

// The texel edges where a driver may keep a tile, cache line or block 16, 32, 64 or 128 texels wide: every
// multiple of 16 inside an axis of `size` texels, ascending.
inline constexpr uint32_t kBoundaryStride = 16;
std::vector<uint32_t> boundary_texels(uint32_t size);

// n coordinates whose two linear taps straddle one of boundary_texels(size) (taps b − 1 and b): the
// coordinate u = s · size − 0.5 uniform in [b − 1, b), a quarter at the ends of that interval and one ulp
// inside them; where the axis has no boundary, probe_coordinates in [0, 1].
std::vector<float> boundary_coordinates(uint32_t size, uint32_t n, std::mt19937_64& rng);

}  // namespace pvtc::gpu
