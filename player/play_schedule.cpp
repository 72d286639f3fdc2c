#include "player/play_schedule.h"

#include <cmath>
#include <stdexcept>

namespace pvtc::player {

PlaySchedule::PlaySchedule(Format format, uint32_t steps)
    : format_(format), steps_(steps), groups_(group_count(format, steps)) {
  if (steps == 0) throw std::invalid_argument("PlaySchedule: no steps");
}

FramePlan PlaySchedule::frame(uint64_t f) const {
  FramePlan p;
  p.step = uint32_t(f % steps_);
  p.group = group_of_step(format_, p.step);
  p.channel = channel_of_step(format_, p.step);
  p.new_group = f == 0 || group_of_step(format_, uint32_t((f - 1) % steps_)) != p.group;
  return p;
}

// One pass over the steps visits groups 0 .. G−1 in order, each once; the wrap from the last step to
// step 0 changes the group unless there is only one.
uint32_t PlaySchedule::load_group(uint64_t n) const { return uint32_t(n % groups_); }

uint64_t PlaySchedule::loads_for(uint64_t frames) const {
  if (frames == 0) return 0;
  if (groups_ == 1) return 1;
  const uint64_t passes = frames / steps_, rest = frames % steps_;
  return passes * groups_ + (rest ? uint64_t(group_of_step(format_, uint32_t(rest - 1))) + 1 : 0);
}

std::array<double, 3> view_rotation(uint64_t frame, double deg_per_frame) {
  const double a = std::fmod(double(frame) * deg_per_frame, 360.0);
  return {a, a, 0.0};
}

}  // namespace pvtc::player
