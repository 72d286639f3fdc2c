// The options of the gl module's commands (play, probe, gpuinfo) as plain structs. pvtc parses them
// (gl_args.cpp, CLI11) and hands the filled struct to the module's entry (cli/gl/module.h), so no CLI11
// type or closure crosses the dlopen boundary and `pvtc play --help` loads no module.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli/gl_options.h"
#include "reference/transfer_function.h"

namespace pvtc::cli {

// pvtc play (cli/gl/cmd_play.cpp).
struct PlayArgs {
  std::string input, size = "256x256", tf = std::string(reference::kDefaultTransferFunction), pipeline = "threaded",
                     cache = "warm", io = "cached";
  std::string json;
  std::string window = "auto", on_error = "stop", screenshot;
  uint64_t frames = 0, screenshot_frame = 0;
  bool loop = false, no_render = false;
  uint32_t slices = 0, loaders = 2, ring = 4;
  GlOptions gl;
};

// pvtc probe (cli/gl/cmd_probe.cpp).
struct ProbeArgs {
  bool json = false;
  GlOptions gl;
  std::vector<std::string> names;  // --probe, unchecked: the module says which are unknown
  uint32_t samples = 65536;
  uint64_t seed = 1;
};

// pvtc gpuinfo (cli/gl/cmd_gpuinfo.cpp).
struct GpuinfoArgs {
  GlOptions gl;
  bool list = false, all_extensions = false;
};

// Each command's options, bound to its struct.
void add_options(CLI::App& app, PlayArgs& a);
void add_options(CLI::App& app, ProbeArgs& a);
void add_options(CLI::App& app, GpuinfoArgs& a);

}  // namespace pvtc::cli
