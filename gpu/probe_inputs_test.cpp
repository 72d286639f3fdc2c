// The probes' coordinates (gpu/probe_inputs.h) without a GL context: boundary coordinates straddle a texel
// edge at a multiple of 16, as the float rule of the float32 model computes the taps (and, but for the
// coordinate's own rounding, the fixed-point rule); an axis without such an edge gets coordinates inside it.
#include <catch2/catch.hpp>

#include <random>

#include "gpu/probe_inputs.h"
#include "reference/fast_taps.h"
#include "reference/float32_filter.h"

namespace pvtc::gpu {

TEST_CASE("boundary coordinates straddle the texel edges at multiples of 16", "[probe]") {
  CHECK(boundary_texels(16).empty());
  CHECK(boundary_texels(17) == std::vector<uint32_t>{16});
  CHECK(boundary_texels(129) == std::vector<uint32_t>{16, 32, 48, 64, 80, 96, 112, 128});
  std::mt19937_64 rng(5);
  for (uint32_t size : {33u, 129u, 200u, 255u}) {
    const auto edges = boundary_texels(size);
    size_t fixed_straddles = 0;
    std::vector<bool> seen(edges.size(), false);
    const auto s = boundary_coordinates(size, 4096, rng);
    REQUIRE(s.size() == 4096);
    for (float c : s) {
      const reference::FloatTaps f = reference::float_taps_clamp(c, int32_t(size));
      INFO("size " << size << ", s " << c << ", taps " << f.i0 << "-" << f.i1);
      REQUIRE(f.i1 == f.i0 + 1);
      REQUIRE(f.i1 % 16 == 0);
      seen[size_t(f.i1 / 16 - 1)] = true;
      const reference::Taps x = reference::clamp_taps(c, float(size) * 256.0f, int32_t(size));
      fixed_straddles += x.i1 % 16 == 0;
    }
    for (bool b : seen) CHECK(b);            // every edge drawn
    CHECK(fixed_straddles > 4096 * 8 / 10);  // the samples one ulp below an edge round past it there
  }
  for (float c : boundary_coordinates(9, 256, rng)) CHECK((c >= 0.0f && c <= 1.0f));
}

}  // namespace pvtc::gpu
