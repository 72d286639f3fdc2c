// The window of `pvtc play --window` (docs/player.md, "The window"): a GLFW window with an OpenGL 4.5 core
// context in which the player renders exactly as it does headless (gpu::SliceRenderer into its own
// framebuffer object); each frame is then blitted 1:1 into the window, so the window shows the headless
// frame bit for bit. Keyboard and mouse events go to a player::PlayControls. GLFW itself is in the window
// module (cli/gl/window_module.h), loaded when a window is opened.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cli/gl/window_module.h"
#include "gpu/context.h"
#include "gpu/slice_renderer.h"
#include "player/play_controls.h"

namespace pvtc::cli {

class PlayWindow {
 public:
  // Opens a width × height window (not resizable) whose context is current on this thread. Returns null
  // and sets *why_not when there is no display (neither DISPLAY nor WAYLAND_DISPLAY set), the window module
  // cannot be loaded, GLFW cannot initialise, or the window or an OpenGL 4.5 core context cannot be made.
  static std::unique_ptr<PlayWindow> open(uint32_t width, uint32_t height, const std::string& title,
                                          player::PlayControls& controls, std::string* why_not);
  ~PlayWindow();
  PlayWindow(const PlayWindow&) = delete;
  PlayWindow& operator=(const PlayWindow&) = delete;

  gpu::GlContext& context() { return *ctx_; }
  // Handles pending events (waiting up to `wait_s` seconds for one if > 0); false once the window was closed.
  bool poll(double wait_s = 0);
  void set_title(const std::string& title);
  // Blits the renderer's last frame into the window and shows it. With `read_back`, returns the window's
  // back buffer as it was shown (RGBA8, row 0 at the bottom; width × height of the framebuffer).
  std::vector<uint8_t> present(const gpu::SliceRenderer& renderer, bool read_back, uint32_t* fb_width,
                               uint32_t* fb_height);
  int alpha_bits() const { return alpha_bits_; }

 private:
  PlayWindow() = default;
  const WindowModule* glfw_ = nullptr;
  WindowEvents events_;
  void* window_ = nullptr;
  std::unique_ptr<gpu::GlContext> ctx_;  // destroyed before the window it wraps
  int alpha_bits_ = 0;
};

}  // namespace pvtc::cli
