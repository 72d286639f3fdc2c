#include <catch2/catch.hpp>

#include "player/play_controls.h"
#include "player/play_schedule.h"

using namespace pvtc::player;

TEST_CASE("undisturbed, the controls play the headless schedule: position = frames shown", "[player][controls]") {
  PlayControls c(3);
  for (uint64_t f = 0; f < 10; ++f) {
    REQUIRE(c.next_frame());
    CHECK(c.position() == f);
    CHECK(c.rotation_deg() == view_rotation(f));
  }
  CHECK(c.playing());
  CHECK_FALSE(c.quit());
}

TEST_CASE("space pauses and resumes; paused, a frame is shown only after a change", "[player][controls]") {
  PlayControls c(3);
  REQUIRE(c.next_frame());
  REQUIRE(c.next_frame());
  CHECK(c.position() == 1);
  c.key(ControlKey::Space);
  CHECK_FALSE(c.playing());
  CHECK(c.next_frame());        // the key press itself is a change (the title shows "paused")
  CHECK(c.position() == 1);     // but the position stays
  CHECK_FALSE(c.next_frame());  // nothing new: no frame
  CHECK_FALSE(c.next_frame());
  c.key(ControlKey::Space);
  CHECK(c.next_frame());
  CHECK(c.position() == 2);
}

TEST_CASE("the arrows pause and step one frame back or forward, never before frame 0", "[player][controls]") {
  PlayControls c(3);
  REQUIRE(c.next_frame());
  c.key(ControlKey::Left);  // at frame 0: stays
  CHECK_FALSE(c.playing());
  CHECK(c.next_frame());
  CHECK(c.position() == 0);
  c.key(ControlKey::Right);
  c.key(ControlKey::Right);
  CHECK(c.next_frame());
  CHECK(c.position() == 2);
  c.key(ControlKey::Left);
  CHECK(c.next_frame());
  CHECK(c.position() == 1);
  CHECK(c.rotation_deg() == view_rotation(1));  // the view follows the position
  CHECK_FALSE(c.next_frame());
}

TEST_CASE("a left-button drag turns the view, R resets it, moves without the button do nothing", "[player][controls]") {
  PlayControls c(3);
  REQUIRE(c.next_frame());
  c.key(ControlKey::Space);
  REQUIRE(c.next_frame());
  c.cursor(50, 50);  // no button: ignored
  CHECK_FALSE(c.next_frame());
  c.button(true, 10, 20);
  c.cursor(30, 20);  // 20 px right: +10° about Y
  c.cursor(30, 0);   // 20 px up: −10° about X
  c.button(false, 30, 0);
  c.cursor(90, 90);  // released: ignored
  CHECK(c.next_frame());
  const auto base = view_rotation(0);
  CHECK(c.rotation_deg()[0] == Approx(base[0] - 20 * PlayControls::kDegPerPixel));
  CHECK(c.rotation_deg()[1] == Approx(base[1] + 20 * PlayControls::kDegPerPixel));
  CHECK(c.rotation_deg()[2] == 0);
  c.key(ControlKey::R);
  CHECK(c.next_frame());
  CHECK(c.rotation_deg() == base);
}

TEST_CASE("T cycles the transfer-function presets, Esc and Q quit, other keys change nothing", "[player][controls]") {
  PlayControls c(3);
  REQUIRE(c.next_frame());
  c.key(ControlKey::Space);
  REQUIRE(c.next_frame());
  CHECK(c.preset() == 0);
  for (uint32_t want : {1u, 2u, 0u, 1u}) {
    c.key(ControlKey::T);
    CHECK(c.preset() == want);
    CHECK(c.next_frame());
  }
  c.key(ControlKey::Other);
  CHECK_FALSE(c.next_frame());
  for (ControlKey k : {ControlKey::Escape, ControlKey::Q}) {
    PlayControls q(1);
    REQUIRE(q.next_frame());
    q.key(k);
    CHECK(q.quit());
    CHECK_FALSE(q.next_frame());
  }
  CHECK_THROWS_AS(PlayControls(0), std::invalid_argument);
}
