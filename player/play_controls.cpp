#include "player/play_controls.h"

#include <stdexcept>

#include "player/play_schedule.h"

namespace pvtc::player {

PlayControls::PlayControls(uint32_t presets, double deg_per_frame) : presets_(presets), deg_per_frame_(deg_per_frame) {
  if (presets == 0) throw std::invalid_argument("PlayControls: no transfer-function presets");
}

void PlayControls::key(ControlKey k) {
  switch (k) {
    case ControlKey::Space:
      playing_ = !playing_;
      break;
    case ControlKey::Left:
      playing_ = false;
      if (position_ > 0) --position_;  // the first frame has nothing before it
      break;
    case ControlKey::Right:
      playing_ = false;
      ++position_;
      break;
    case ControlKey::T:
      preset_ = (preset_ + 1) % presets_;
      break;
    case ControlKey::R:
      drag_x_deg_ = drag_y_deg_ = 0;
      break;
    case ControlKey::Escape:
    case ControlKey::Q:
      quit_ = true;
      break;
    case ControlKey::Other:
      return;
  }
  changed_ = true;
}

void PlayControls::button(bool left_down, double x, double y) {
  dragging_ = left_down;
  last_x_ = x;
  last_y_ = y;
}

void PlayControls::cursor(double x, double y) {
  if (!dragging_) return;
  drag_y_deg_ += (x - last_x_) * kDegPerPixel;
  drag_x_deg_ += (y - last_y_) * kDegPerPixel;
  last_x_ = x;
  last_y_ = y;
  changed_ = true;
}

bool PlayControls::next_frame() {
  if (quit_) return false;
  bool show = changed_ || !started_;
  if (started_ && playing_) {
    ++position_;
    show = true;
  }
  started_ = true;
  changed_ = false;
  return show;
}

std::array<double, 3> PlayControls::rotation_deg() const {
  std::array<double, 3> r = view_rotation(position_, deg_per_frame_);
  r[0] += drag_x_deg_;
  r[1] += drag_y_deg_;
  return r;
}

}  // namespace pvtc::player
