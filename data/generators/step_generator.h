// The interface each data set implements (internal to data/): one z-slice of one step at a time, so the
// registry's driver can run the slices of a step in parallel and report progress.
#pragma once

#include <cstdint>
#include <memory>

#include "codec/volume.h"

namespace pvtc::data {

class StepGenerator {
 public:
  virtual ~StepGenerator() = default;
  // Called once per step, serially, before that step's slices (per-step precomputation).
  virtual void begin_step(uint32_t t) {}
  // Fills slice z of step t: size.x × size.y floats, x fastest. Called concurrently for different z.
  virtual void slice(uint32_t t, uint32_t z, float* out) const = 0;
};

// Normalised time of step t: 0 for the first, 1 for the last step (0 if there is only one).
inline double normalised_time(uint32_t t, uint32_t steps) { return steps > 1 ? double(t) / double(steps - 1) : 0.0; }

std::unique_ptr<StepGenerator> make_vortex(Extent3 size, uint32_t steps, uint64_t seed);
std::unique_ptr<StepGenerator> make_jet(Extent3 size, uint32_t steps, uint64_t seed);
std::unique_ptr<StepGenerator> make_head(Extent3 size, uint32_t steps, uint64_t seed);
std::unique_ptr<StepGenerator> make_marschner_lobb(Extent3 size, uint32_t steps, uint64_t seed);

}  // namespace pvtc::data
