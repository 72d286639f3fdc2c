// The window module's entry (cli/gl/window_module.h).
#include "cli/gl/window_module.h"

#include "util/module.h"

namespace {
const pvtc::cli::WindowModule kTable{&pvtc::cli::open_glfw_window,      &pvtc::cli::close_glfw_window,
                                     &pvtc::cli::poll_glfw_window,      &pvtc::cli::set_glfw_window_title,
                                     &pvtc::cli::glfw_framebuffer_size, &pvtc::cli::swap_glfw_window};
}
PVTC_MODULE(window, kTable)
