#include <catch2/catch.hpp>

#include "player/play_schedule.h"

using namespace pvtc;
using namespace pvtc::player;

TEST_CASE("frame f shows step f mod T from the group and channel that hold it", "[player]") {
  for (Format fmt : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (uint32_t steps : {1u, 2u, 3u, 7u, 9u}) {
      const PlaySchedule s(fmt, steps);
      uint64_t loads = 0;
      for (uint64_t f = 0; f < 5 * steps + 2; ++f) {
        const FramePlan p = s.frame(f);
        CHECK(p.step == f % steps);
        CHECK(p.group == group_of_step(fmt, p.step));
        CHECK(p.channel == channel_of_step(fmt, p.step));
        CHECK(group_step(fmt, p.group, p.channel, steps) == p.step);
        if (p.new_group) {
          CHECK(s.load_group(loads) == p.group);  // the loads are the group changes, in order
          ++loads;
        }
        CHECK(s.loads_for(f + 1) == loads);
      }
    }
}

TEST_CASE("one group is loaded once however long it plays", "[player]") {
  const PlaySchedule s(Format::PVTC, 3);
  CHECK(s.groups() == 1);
  CHECK(s.loads_for(1000) == 1);
}

TEST_CASE("the view starts along -Z and turns 2 degrees about X and Y per frame", "[player]") {
  CHECK(view_rotation(0) == std::array<double, 3>{0, 0, 0});
  CHECK(view_rotation(1) == std::array<double, 3>{2, 2, 0});
  CHECK(view_rotation(181)[0] == Approx(2.0));
}
