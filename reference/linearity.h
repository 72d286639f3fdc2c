// Interpolation linearity of the E-PVTC correction (SPEC §4, eq. 4.7): filtering colour and CCC with the same
// weights and then correcting equals correcting and then filtering in exact arithmetic; 8-bit lerps and the
// clamp of the corrected texels make them differ. Measured over every sample of a frame (each pixel's
// samples on every slice inside the volume, the renderer's coordinates), per filter model, and as the
// difference of the two final images.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "codec/rgba8.h"
#include "codec/volume.h"
#include "reference/scene.h"

namespace pvtc::reference {

// |clamp(filter-then-correct, 0, 255) − correct-then-filter| in LSB, binned (the transfer-function lookup
// clamps the former; the latter's texels are clamped by ccc_correct8).
struct DifferenceStats {
  static constexpr double kEdges[] = {0, 0.125, 0.25, 0.5, 1, 2, 4, 8};  // bin i: (edge[i−1], edge[i]]; bin 0: == 0
  uint64_t samples = 0;
  double max = 0, sum = 0;
  std::vector<uint64_t> bins = std::vector<uint64_t>(std::size(kEdges) + 1, 0);  // last: > 8 LSB
  void add(double d);
  void merge(const DifferenceStats& o);
  double mean() const { return samples ? sum / samples : 0; }
};

struct LinearityReport {
  // 8-bit fixed-point model (llvmpipe): c, k filtered in 8 bits then c + k·scale − 7, against texels
  // corrected in 8 bits (codec/ccc.h ccc_correct8, clamped) then filtered in 8 bits.
  DifferenceStats fixed8;
  // Float model: the same with exact weights in double.
  DifferenceStats float_model;
  // The final images: the scene rendered by the reference (filter then correct, as the GL path) and with
  // the texels corrected before filtering.
  uint64_t pixels = 0, differing_pixels = 0;
  int max_channel_diff = 0;
};

// `texels`: decode_group_texels() of an E-PVTC group (padded extent); `channel`: the step within the group.
LinearityReport measure_linearity(const Scene& scene, Extent3 extent, std::span<const Rgba8> texels, uint32_t channel);

}  // namespace pvtc::reference
