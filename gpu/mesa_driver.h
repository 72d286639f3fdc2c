// The Mesa drivers `--driver` names, apart from the EGL code in context.cpp: the commands that only name a
// driver (the reference's default model, the conformance runner) then link no GL library (cli/gl/module.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace pvtc::gpu {

// Which of Mesa's software drivers the surfaceless platform loads (GALLIUM_DRIVER). Mesa picks the driver
// when a process first initialises the display, so a process holds one of them.
enum class MesaDriver : uint8_t {
  Auto = 0,      // whatever Mesa picks: a GPU's Mesa driver or llvmpipe, as without the option
  Llvmpipe = 1,  // SPEC §7
  Softpipe = 2,  // SPEC §11: OpenGL 3.3 core only
};
std::string_view to_string(MesaDriver d);
// "auto", "llvmpipe", "softpipe"; anything else throws UnsupportedError naming what there is.
MesaDriver parse_mesa_driver(std::string_view name);
// What `--driver` can name here, for messages and --help.
std::string offered_drivers();

}  // namespace pvtc::gpu
