#include "cli/gl/play_window.h"

#include <algorithm>
#include <cstdlib>

#include "gpu/gl.h"
#include "gpu/gl_error.h"
#include "util/module.h"

namespace pvtc::cli {

const WindowModule& window_module() { return module_api<WindowModule>(kWindowModuleName, "opening a window"); }

std::unique_ptr<PlayWindow> PlayWindow::open(uint32_t width, uint32_t height, const std::string& title,
                                             player::PlayControls& controls, std::string* why_not) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) {
    *why_not = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set";
    return nullptr;
  }
  std::unique_ptr<PlayWindow> w(new PlayWindow());
  try {
    w->glfw_ = &window_module();
  } catch (const ModuleError& e) {
    *why_not = e.what();
    return nullptr;
  }
  w->events_.user = &controls;
  w->events_.key = [](void* c, player::ControlKey key) { static_cast<player::PlayControls*>(c)->key(key); };
  w->events_.button = [](void* c, bool pressed, double x, double y) {
    static_cast<player::PlayControls*>(c)->button(pressed, x, y);
  };
  w->events_.cursor = [](void* c, double x, double y) { static_cast<player::PlayControls*>(c)->cursor(x, y); };
  w->window_ = w->glfw_->open(width, height, title.c_str(), &w->events_, why_not);
  if (!w->window_) {
    w->glfw_ = nullptr;  // open() terminated GLFW itself
    return nullptr;
  }
  w->ctx_ = std::make_unique<gpu::GlContext>(gpu::AdoptCurrentContext{"GLFW window", true});
  PVTC_GL(glBindFramebuffer(GL_FRAMEBUFFER, 0));
  PVTC_GL(glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                                                &w->alpha_bits_));
  return w;
}

PlayWindow::~PlayWindow() {
  ctx_.reset();
  if (glfw_) glfw_->close(window_);
}

bool PlayWindow::poll(double wait_s) { return glfw_->poll(window_, wait_s); }

void PlayWindow::set_title(const std::string& title) { glfw_->set_title(window_, title.c_str()); }

std::vector<uint8_t> PlayWindow::present(const gpu::SliceRenderer& renderer, bool read_back, uint32_t* fb_width,
                                         uint32_t* fb_height) {
  int fw = 0, fh = 0;
  glfw_->framebuffer_size(window_, &fw, &fh);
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
  glfw_->swap(window_);
  return pixels;
}

}  // namespace pvtc::cli
