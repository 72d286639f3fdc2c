#include "cli/play_window.h"

#include <algorithm>
#include <cstdlib>

#include "gpu/gl.h"
// GLFW after epoxy (gpu/gl.h): epoxy provides the GL declarations, GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gpu/gl_error.h"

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

player::PlayControls& controls_of(GLFWwindow* w) {
  return *static_cast<player::PlayControls*>(glfwGetWindowUserPointer(w));
}

}  // namespace

std::unique_ptr<PlayWindow> PlayWindow::open(uint32_t width, uint32_t height, const std::string& title,
                                             player::PlayControls& controls, std::string* why_not) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) {
    *why_not = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set";
    return nullptr;
  }
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    *why_not = "GLFW cannot initialise: " + g_glfw_error;
    return nullptr;
  }
  std::unique_ptr<PlayWindow> w(new PlayWindow());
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
  w->window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!w->window_) {  // the GL path's baseline, as for headless contexts (gpu/context.h)
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    w->window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  }
  if (!w->window_) {
    *why_not = "GLFW cannot open a window with an OpenGL 4.5 or 3.3 core context: " + g_glfw_error;
    return nullptr;  // the destructor terminates GLFW
  }
  glfwMakeContextCurrent(w->window_);
  glfwSwapInterval(0);  // the player measures its own pace; a display's refresh would cap it
  w->ctx_ = std::make_unique<gpu::GlContext>(gpu::AdoptCurrentContext{"GLFW window", true});
  PVTC_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
  PVTC_GL(glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                                                &w->alpha_bits_));

  glfwSetWindowUserPointer(w->window_, &controls);
  glfwSetKeyCallback(w->window_, [](GLFWwindow* win, int key, int, int action, int) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) controls_of(win).key(control_key(key));
  });
  glfwSetMouseButtonCallback(w->window_, [](GLFWwindow* win, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    controls_of(win).button(action == GLFW_PRESS, x, y);
  });
  glfwSetCursorPosCallback(w->window_, [](GLFWwindow* win, double x, double y) { controls_of(win).cursor(x, y); });
  return w;
}

PlayWindow::~PlayWindow() {
  ctx_.reset();
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool PlayWindow::poll(double wait_s) {
  if (wait_s > 0)
    glfwWaitEventsTimeout(wait_s);
  else
    glfwPollEvents();
  return !glfwWindowShouldClose(window_);
}

void PlayWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

std::vector<uint8_t> PlayWindow::present(const gpu::SliceRenderer& renderer, bool read_back, uint32_t* fb_width,
                                         uint32_t* fb_height) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  const GLint w = GLint(renderer.scene().width), h = GLint(renderer.scene().height);
  PVTC_GL(glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0));
  PVTC_GL(glBindFramebuffer(GL_READ_FRAMEBUFFER, renderer.framebuffer()));
  if (fw == w && fh == h) {
    PVTC_GL(glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST));
  } else {
    // A framebuffer of another size (a HiDPI scale, a window manager's choice): fit, keep the aspect.
    PVTC_GL(glViewport(0, 0, fw, fh));
    PVTC_GL(glClearColor(0, 0, 0, 1));
    PVTC_GL(glClear(GL_COLOR_BUFFER_BIT));
    const double s = std::min(double(fw) / w, double(fh) / h);
    const GLint dw = GLint(w * s), dh = GLint(h * s), x0 = (fw - dw) / 2, y0 = (fh - dh) / 2;
    PVTC_GL(glBlitFramebuffer(0, 0, w, h, x0, y0, x0 + dw, y0 + dh, GL_COLOR_BUFFER_BIT, GL_LINEAR));
  }
  std::vector<uint8_t> pixels;
  if (read_back) {
    pixels.resize(size_t(fw) * size_t(fh) * 4);
    PVTC_GL(glBindFramebuffer(GL_READ_FRAMEBUFFER, 0));
    PVTC_GL(glReadBuffer(GL_BACK));  // what is about to be shown
    PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
    PVTC_GL(glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data()));
    *fb_width = uint32_t(fw);
    *fb_height = uint32_t(fh);
  }
  glfwSwapBuffers(window_);
  return pixels;
}

}  // namespace pvtc::cli
