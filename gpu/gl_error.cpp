#include "gpu/gl_error.h"

#include <cstdio>
#include <cstring>

#include "gpu/gl.h"
#include "util/error.h"

namespace pvtc::gpu {
namespace {
thread_local std::string t_debug_message;
}

void record_debug_message(const std::string& message) { t_debug_message = message; }

std::string gl_enum_name(unsigned e) {
  switch (e) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case 0x0507:
      return "GL_CONTEXT_LOST";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "GL error 0x%04X", e);
  return buf;
}

void check_gl(const char* call, const char* file, int line) {
  const GLenum err = glGetError();
  if (err == GL_NO_ERROR) {
    t_debug_message.clear();
    return;
  }
  // Drain the other pending errors, boundedly: a lost context may report GL_CONTEXT_LOST on every call.
  for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i) {
  }
  if (err == 0x0507 /* GL_CONTEXT_LOST */)
    throw UnsupportedError(std::string("the OpenGL context was lost (GPU reset, driver failure or device removed) "
                                       "at ") +
                           call + "; nothing more can be drawn with it: run the command again");
  std::string what = std::string(call) + ": " + gl_enum_name(err);
  if (!t_debug_message.empty()) what += " (" + t_debug_message + ")";
  t_debug_message.clear();
  char where[64];
  const char* base = std::strrchr(file, '/');
  std::snprintf(where, sizeof where, " [%s:%d]", base ? base + 1 : file, line);
  throw GlError(what + where);
}

}  // namespace pvtc::gpu
