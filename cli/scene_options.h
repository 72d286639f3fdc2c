// The scene options shared by the commands that draw a container's step (pvtc render, pvtc trace): their
// names and help, bound to the request layer's scene (request/render_request.h: its defaults and checks).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "container/container.h"
#include "reference/scene.h"
#include "request/render_request.h"

namespace pvtc::cli {

// The request's scene, with the words the command line gives as text: the size as WIDTHxHEIGHT, the
// rotation as a list, and a region of the view.
struct SceneOptions : request::SceneRequest {
  std::vector<double> rotation{rotate.begin(), rotate.end()};
  std::string size = std::to_string(width) + "x" + std::to_string(height), region;
};

// Adds --step, --rotate, --scale, --size, --region, --slices, --tf, --layers and --ccc to `app`, bound to `o`.
void add_scene_options(CLI::App& app, SceneOptions& o);

// The scene of `o` for the container with header `h` read from `input` (UsageError for a step it lacks).
reference::Scene make_scene(const SceneOptions& o, const ContainerHeader& h, const std::string& input);

}  // namespace pvtc::cli
