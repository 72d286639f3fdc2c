// The PVTC (BC1) and E-PVTC (BC2) block encoders (SPEC §2, §4): one 4×4 block of three time steps in,
// one block out. The error metric is always the palette of the targeted decode profile, so a block aimed
// at llvmpipe is optimal for llvmpipe's arithmetic. Channels are independent time steps, not colours:
// the metric is a plain (optionally per-channel weighted) sum of squared errors. Thread-safe; the output
// depends only on the inputs (no global state), so parallel encoding is deterministic.
//
// Quality levels (one place, no silent fallback — Quality is an enum):
//   fast: principal-axis extremes, one least-squares refinement on the quantised palette.
//   high: fast's candidates plus a 4-cluster fit along the principal axis, least-squares refinement and a
//         ±1 coordinate descent over the six endpoint fields, all on the quantised profile palette;
//         PVTC also tries 3-colour mode (with black) and keeps it only where it lowers the error.
//   max:  high with the best several cluster partitions of two orderings (principal axis and the found
//         endpoints' axis), a wider descent (±1, ±2, both endpoints at once); E-PVTC alternates colour
//         fits against the CCC-corrected targets with the per-texel CCC choice (endpoints chosen jointly
//         with the correction).
#pragma once

#include <array>
#include <cstdint>

#include "codec/profile.h"
#include "codec/quality.h"

namespace pvtc {

struct BlockEncodeParams {
  DecodeProfile profile = DecodeProfile::Ideal;
  Quality quality = Quality::High;
  std::array<int, 3> weights{1, 1, 1};  // per channel (R, G, B) weights of the squared error
  // Even out the R/G/B precision (SPEC §4): fit with kEvenPrecisionWeights instead of `weights`.
  bool even_precision = false;
  CccFormula ccc = CccFormula::Exact;  // E-PVTC only
};

// texels[i][c]: texel i (= 4·row + col) of channel c (the three steps of the group).
using BlockTexels = std::array<std::array<uint8_t, 3>, 16>;

// Writes an 8-byte BC1 block; returns its weighted squared error under the profile.
uint64_t encode_pvtc_block(const BlockTexels& texels, const BlockEncodeParams& p, uint8_t out[8]);
// Writes a 16-byte BC2 block (c0 > c1 always); returns the weighted squared error of the corrected values.
uint64_t encode_epvtc_block(const BlockTexels& texels, const BlockEncodeParams& p, uint8_t out[16]);

// The channel weights of even_precision: the 5-bit channels R and B count twice, so the shared codes
// serve them more and the 6-bit G less (measured in docs/codec.md, "Uneven channel precision").
inline constexpr std::array<int, 3> kEvenPrecisionWeights{2, 1, 2};

}  // namespace pvtc
