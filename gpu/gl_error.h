// GL errors as exceptions that name the call. The context installs a synchronous KHR_debug callback that
// keeps the driver's message; PVTC_GL(call) runs the call and throws GlError with the call's text, the
// error enum and that message. Use it on every call that can fail (uploads, allocations, state).
#pragma once

#include <stdexcept>
#include <string>

namespace pvtc::gpu {

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GlError if glGetError() reports an error; `call` is the source text of the call.
void check_gl(const char* call, const char* file, int line);
// Called by the debug callback (context.cpp): keeps the latest error message of this thread.
void record_debug_message(const std::string& message);
std::string gl_enum_name(unsigned e);

}  // namespace pvtc::gpu

#define PVTC_GL(call)                                 \
  do {                                                \
    call;                                             \
    ::pvtc::gpu::check_gl(#call, __FILE__, __LINE__); \
  } while (0)
