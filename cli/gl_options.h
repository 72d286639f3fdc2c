// The options that choose the OpenGL implementation, shared by every command that makes a GL context
// (render, probe, conform, play, gpuinfo): one definition of --device and --driver, their help and checks.
#pragma once

#include <string>

#include "gpu/context.h"
#include "reference/driver_model.h"

namespace CLI {
class App;
}  // namespace CLI

namespace pvtc::cli {

struct GlOptions {
  int device = -1;
  std::string driver = "auto";
};

// Adds --device and --driver to `app`, bound to `o`.
void add_gl_options(CLI::App& app, GlOptions& o);

// The context options they ask for: UsageError for a bad --device or --device with a software --driver,
// UnsupportedError (exit 5) for a driver this machine does not offer.
gpu::ContextOptions context_options(const GlOptions& o, bool debug = true);

}  // namespace pvtc::cli
