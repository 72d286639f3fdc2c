// The commands of the gl module (cli/gl/module.h), listed here by name and summary and their options parsed
// here (gl_args.cpp), so that `pvtc --help`, a command's --help and every other command run without loading
// it; a GL command loads it once its options are parsed, to run.
#include <memory>

#include "cli/command.h"
#include "cli/gl/module.h"
#include "util/module.h"

namespace pvtc::cli {

const GlModule& gl_module(const std::string& purpose) { return module_api<GlModule>(kGlModuleName, purpose); }

namespace {

// The command's options, then its run through the module's entry `run`.
template <typename Args>
CommandSetup gl_command(const char* purpose, int (*GlModule::*run)(const Args&)) {
  return [purpose, run](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    add_options(app, *a);
    return [purpose, run, a] { return (gl_module(purpose).*run)(*a); };
  };
}

PVTC_COMMAND(play, "play",
             "Play a container file out of core through the OpenGL renderer (headless or in a window), "
             "with timings",
             gl_command("pvtc play", &GlModule::play));
PVTC_COMMAND(probe, "probe",
             "Compare the GL driver's filtering, layer selection, blending and S3TC decode with the CPU models",
             gl_command("pvtc probe", &GlModule::probe));
PVTC_COMMAND(gpuinfo, "gpuinfo", "Show the headless OpenGL context: EGL platform/devices, renderer, extensions",
             gl_command("pvtc gpuinfo", &GlModule::gpuinfo));

}  // namespace
}  // namespace pvtc::cli
