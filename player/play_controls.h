// The window's controls as a state machine, apart from any window system (docs/player.md, "The window"):
// input events in, what to show next out. The window feeds GLFW's events here; tests feed them directly.
//
//   left-button drag  turns the view (0.5° per pixel: x about Y, y about X), added to the turning view
//   space             play / pause
//   left / right      pause and step back / forward one step (one frame of the schedule)
//   T                 next transfer-function preset;  R  resets the view (the drag);  Esc / Q  quits
//
// Undisturbed, the window shows exactly what the headless player shows: position p = the frames played,
// step p mod T, view view_rotation(p).
#pragma once

#include <array>
#include <cstdint>

namespace pvtc::player {

enum class ControlKey : uint8_t { Space, Left, Right, T, R, Escape, Q, Other };

class PlayControls {
 public:
  // `presets`: how many transfer functions T cycles through (index 0 first).
  explicit PlayControls(uint32_t presets, double deg_per_frame = 2.0);

  void key(ControlKey k);
  void button(bool left_down, double x, double y);  // the left button went down (true) or up (false) at x, y
  void cursor(double x, double y);                  // the pointer moved (drags while the left button is down)

  // Asked before each frame: true if a frame should be rendered now, at position(). The first call shows
  // position 0; later ones advance it by one while playing; paused, true only when something changed.
  bool next_frame();

  uint64_t position() const { return position_; }
  std::array<double, 3> rotation_deg() const;  // view_rotation(position) + the drag
  uint32_t preset() const { return preset_; }
  bool playing() const { return playing_; }
  bool quit() const { return quit_; }
  static constexpr double kDegPerPixel = 0.5;

 private:
  uint32_t presets_;
  double deg_per_frame_;
  uint64_t position_ = 0;
  bool started_ = false, playing_ = true, quit_ = false, changed_ = false;
  bool dragging_ = false;
  double last_x_ = 0, last_y_ = 0;
  double drag_x_deg_ = 0, drag_y_deg_ = 0;  // about X and about Y
  uint32_t preset_ = 0;
};

}  // namespace pvtc::player
