// Bounds for a driver whose filter arithmetic is not modelled (dEQP's approach, SPEC §7 "Other drivers"):
// the values any implementation with p.weight_bits of sub-texel precision could return for a fetch —
// the exact filter over every coordinate within one weight quantum (2^−bits texel) of the true one —
// widened by p.color_threshold_lsb. A cheap check first; the bit-exact model only where one exists.
#pragma once

#include <array>

#include "reference/filter_precision.h"
#include "reference/texel.h"

namespace pvtc::reference {

struct FilterBounds {
  std::array<int, 4> lo{}, hi{};
  bool contains(const Texel& t) const {
    for (int c = 0; c < 4; ++c)
      if (t[c] < lo[c] || t[c] > hi[c]) return false;
    return true;
  }
  // The value in the bounds nearest to t (t itself if contained): |t − clamp(t)| is how far t is outside.
  Texel clamp(const Texel& t) const;
};

// GL_LINEAR fetch of `dims` (1, 2 or 3) axes at (s, tc, r); for dims < 3 `layer` is the z index used.
FilterBounds linear_filter_bounds(const TextureView& t, int dims, float s, float tc, float r, uint32_t layer, Wrap wrap,
                                  const FilterPrecision& p = kD3D11MinimumFilter);

}  // namespace pvtc::reference
