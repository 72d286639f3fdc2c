// The Mesa driver names of --driver, apart from the EGL code in context.cpp: the commands that only name a
// driver (the reference's default model, the conformance runner) then link no GL library (cli/gl/module.h).
#include <string>

#include "gpu/mesa_driver.h"
#include "util/error.h"

namespace pvtc::gpu {

std::string_view to_string(MesaDriver d) {
  switch (d) {
    case MesaDriver::Auto:
      return "auto";
    case MesaDriver::Llvmpipe:
      return "llvmpipe";
    case MesaDriver::Softpipe:
      return "softpipe";
  }
  return "?";
}

std::string offered_drivers() {
  return "'auto' (Mesa's choice, or an EGL device with --device N: pvtc gpuinfo --list) and Mesa's software "
         "drivers on the surfaceless platform, 'llvmpipe' (OpenGL 4.5) and 'softpipe' (OpenGL 3.3)";
}

MesaDriver parse_mesa_driver(std::string_view name) {
  for (MesaDriver d : {MesaDriver::Auto, MesaDriver::Llvmpipe, MesaDriver::Softpipe})
    if (name == to_string(d)) return d;
  throw UnsupportedError("no driver '" + std::string(name) + "' here; this machine offers " + offered_drivers());
}

}  // namespace pvtc::gpu
