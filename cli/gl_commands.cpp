// The commands of the gl module (cli/gl/module.h), listed here by name and summary so that `pvtc --help`
// and every other command run without loading it; a GL command loads it when it is named.
#include "cli/command.h"
#include "cli/gl/module.h"
#include "util/module.h"

namespace pvtc::cli {

const GlModule& gl_module(const std::string& purpose) { return module_api<GlModule>(kGlModuleName, purpose); }

namespace {

PVTC_COMMAND(play, "play",
             "Play a container file out of core through the OpenGL renderer (headless or in a window), "
             "with timings",
             [](CLI::App& app) { return gl_module("pvtc play").setup_play(app); });
PVTC_COMMAND(probe, "probe",
             "Compare the GL driver's filtering, layer selection, blending and S3TC decode with the CPU models",
             [](CLI::App& app) { return gl_module("pvtc probe").setup_probe(app); });
PVTC_COMMAND(gpuinfo, "gpuinfo", "Show the headless OpenGL context: EGL platform/devices, renderer, extensions",
             [](CLI::App& app) { return gl_module("pvtc gpuinfo").setup_gpuinfo(app); });

}  // namespace
}  // namespace pvtc::cli
