// The window module's GLFW side (cli/gl/window_module.h): window, context, events. Nothing here calls OpenGL.
#include <string>

#include "cli/gl/window_module.h"

#define GLFW_INCLUDE_NONE  // no GL header: this file makes no GL calls
#include <GLFW/glfw3.h>

namespace pvtc::cli {
namespace {

std::string g_glfw_error;  // the last GLFW error (GLFW reports them through a callback)
void on_glfw_error(int, const char* description) { g_glfw_error = description ? description : "unknown error"; }

player::ControlKey control_key(int key) {
  switch (key) {
    case GLFW_KEY_SPACE:
      return player::ControlKey::Space;
    case GLFW_KEY_LEFT:
      return player::ControlKey::Left;
    case GLFW_KEY_RIGHT:
      return player::ControlKey::Right;
    case GLFW_KEY_T:
      return player::ControlKey::T;
    case GLFW_KEY_R:
      return player::ControlKey::R;
    case GLFW_KEY_ESCAPE:
      return player::ControlKey::Escape;
    case GLFW_KEY_Q:
      return player::ControlKey::Q;
  }
  return player::ControlKey::Other;
}

const WindowEvents& events_of(GLFWwindow* w) { return *static_cast<const WindowEvents*>(glfwGetWindowUserPointer(w)); }
GLFWwindow* glfw(void* window) { return static_cast<GLFWwindow*>(window); }

}  // namespace

void* open_glfw_window(uint32_t width, uint32_t height, const char* title, const WindowEvents* events,
                       std::string* why_not) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    *why_not = "GLFW cannot initialise: " + g_glfw_error;
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  // The frame is copied, never resampled: fixed size, 8-bit RGBA, no multisampling, no sRGB conversion.
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_ALPHA_BITS, 8);
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(int(width), int(height), title, nullptr, nullptr);
  if (!w) {  // the GL path's baseline, as for headless contexts (gpu/context.h)
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    w = glfwCreateWindow(int(width), int(height), title, nullptr, nullptr);
  }
  if (!w) {
    *why_not = "GLFW cannot open a window with an OpenGL 4.5 or 3.3 core context: " + g_glfw_error;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(0);  // the player measures its own pace; a display's refresh would cap it
  glfwSetWindowUserPointer(w, const_cast<WindowEvents*>(events));
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int) {
    const WindowEvents& e = events_of(win);
    if ((action == GLFW_PRESS || action == GLFW_REPEAT) && e.key) e.key(e.user, control_key(key));
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int) {
    const WindowEvents& e = events_of(win);
    if (button != GLFW_MOUSE_BUTTON_LEFT || !e.button) return;
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    e.button(e.user, action == GLFW_PRESS, x, y);
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
    const WindowEvents& e = events_of(win);
    if (e.cursor) e.cursor(e.user, x, y);
  });
  return w;
}

void close_glfw_window(void* window) {
  if (window) glfwDestroyWindow(glfw(window));
  glfwTerminate();
}

bool poll_glfw_window(void* window, double wait_s) {
  if (wait_s > 0)
    glfwWaitEventsTimeout(wait_s);
  else
    glfwPollEvents();
  return !glfwWindowShouldClose(glfw(window));
}

void set_glfw_window_title(void* window, const char* title) { glfwSetWindowTitle(glfw(window), title); }

void glfw_framebuffer_size(void* window, int* width, int* height) {
  glfwGetFramebufferSize(glfw(window), width, height);
}

void swap_glfw_window(void* window) { glfwSwapBuffers(glfw(window)); }

}  // namespace pvtc::cli
