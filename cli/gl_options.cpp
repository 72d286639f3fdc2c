#include "cli/gl_options.h"

#include <CLI/CLI.hpp>

#include "util/error.h"

namespace pvtc::cli {

void add_gl_options(CLI::App& app, GlOptions& o) {
  app.add_option("--device", o.device, "EGL device index (pvtc gpuinfo --list); -1: Mesa's surfaceless platform")
      ->capture_default_str();
  app.add_option("--driver", o.driver,
                 "OpenGL implementation: auto (Mesa's choice, or the --device), or one of Mesa's software drivers "
                 "on the surfaceless platform: llvmpipe (OpenGL 4.5) or softpipe (OpenGL 3.3, about 50x slower)")
      ->capture_default_str();
}

gpu::ContextOptions context_options(const GlOptions& o, bool debug) {
  if (o.device < -1) throw UsageError("--device must be -1 (surfaceless) or a device index");
  gpu::ContextOptions opt;
  opt.device = o.device;
  opt.debug = debug;
  opt.driver = gpu::parse_mesa_driver(o.driver);
  return opt;
}

}  // namespace pvtc::cli
