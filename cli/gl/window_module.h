// cli/ internal: the window module (util/module.h, cli/gl/window_glfw.cpp). GLFW and the X11 and Wayland
// client libraries it brings (seven shared objects, ~1.4 ms of every process's start-up) are loaded only
// when `pvtc play` opens a window; the OpenGL side of the window (cli/gl/play_window.cpp) is in the gl module.
#pragma once

#include <cstdint>
#include <string>

#include "player/play_controls.h"

namespace pvtc::cli {

inline constexpr const char* kWindowModuleName = "window";
inline constexpr const char* kWindowModuleFormats = "the window of pvtc play --window (GLFW)";

// Where the window's input goes (called on the thread that polls).
struct WindowEvents {
  void* user = nullptr;
  void (*key)(void* user, player::ControlKey key) = nullptr;               // pressed or repeated
  void (*button)(void* user, bool pressed, double x, double y) = nullptr;  // the left mouse button
  void (*cursor)(void* user, double x, double y) = nullptr;                // the pointer moved
};

struct WindowModule {
  // A width × height window (not resizable, 8-bit RGBA, no multisampling, no sRGB, no vsync) whose OpenGL
  // 4.5 core context, else 3.3, is current on this thread; null with *why_not when GLFW cannot initialise
  // or make one. `events` must outlive the window.
  void* (*open)(uint32_t width, uint32_t height, const char* title, const WindowEvents* events, std::string* why_not);
  void (*close)(void* window);                // destroys the window and terminates GLFW
  bool (*poll)(void* window, double wait_s);  // false once the window was closed
  void (*set_title)(void* window, const char* title);
  void (*framebuffer_size)(void* window, int* width, int* height);
  void (*swap)(void* window);
};

const WindowModule& window_module();  // throws pvtc::ModuleError if the module cannot be loaded

// The module's functions (window_glfw.cpp).
void* open_glfw_window(uint32_t width, uint32_t height, const char* title, const WindowEvents* events,
                       std::string* why_not);
void close_glfw_window(void* window);
bool poll_glfw_window(void* window, double wait_s);
void set_glfw_window_title(void* window, const char* title);
void glfw_framebuffer_size(void* window, int* width, int* height);
void swap_glfw_window(void* window);

}  // namespace pvtc::cli
