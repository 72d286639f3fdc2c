// The scene options shared by the commands that draw a container's step (pvtc render, pvtc trace): one
// definition of their names, help and defaults, and of how they become a reference::Scene.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "container/container.h"
#include "reference/scene.h"

namespace pvtc::cli {

struct SceneOptions {
  uint32_t step = 0, slices = 0;
  std::vector<double> rotate{0, 0, 0};
  double scale = 1.0;
  std::string size = "512x512", tf = "vorticity", layers = "fixed8", ccc, region;
};

// Adds --step, --rotate, --scale, --size, --region, --slices, --tf, --layers and --ccc to `app`, bound to `o`.
void add_scene_options(CLI::App& app, SceneOptions& o);

// "WIDTHxHEIGHT" → (width, height); UsageError otherwise.
std::pair<uint32_t, uint32_t> parse_size(const std::string& s);

// The scene of `o` for the container with header `h` read from `input` (UsageError for a step it lacks).
reference::Scene make_scene(const SceneOptions& o, const ContainerHeader& h, const std::string& input);

}  // namespace pvtc::cli
