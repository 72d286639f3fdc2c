// What the player shows when: frame f renders step f mod T (SPEC §10: the whole animation, then again
// when looping), from channel channel_of_step of group group_of_step. A group is loaded and uploaded only
// when it differs from the previous frame's, so the loads form their own sequence, which the loader
// threads work through ahead of the GL thread.
#pragma once

#include <array>
#include <cstdint>

#include "codec/format.h"

namespace pvtc::player {

struct FramePlan {
  uint32_t step = 0, group = 0, channel = 0;
  bool new_group = false;  // the group differs from the previous frame's (always for frame 0)
};

class PlaySchedule {
 public:
  PlaySchedule(Format format, uint32_t steps);
  FramePlan frame(uint64_t f) const;
  // The group of load n (loads numbered in the order frames need them).
  uint32_t load_group(uint64_t n) const;
  // How many loads frames 0 .. frames-1 need.
  uint64_t loads_for(uint64_t frames) const;
  uint32_t groups() const { return groups_; }

 private:
  Format format_;
  uint32_t steps_, groups_;
};

// The view of frame f (SPEC §10): along −Z at first, turning `deg_per_frame` about X and Y every frame.
std::array<double, 3> view_rotation(uint64_t frame, double deg_per_frame = 2.0);

}  // namespace pvtc::player
