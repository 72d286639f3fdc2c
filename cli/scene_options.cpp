#include "cli/scene_options.h"

#include <cstdio>

#include "reference/transfer_function.h"
#include "util/error.h"

namespace pvtc::cli {

void add_scene_options(CLI::App& app, SceneOptions& o) {
  std::string presets;
  for (const auto& n : reference::transfer_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  app.add_option("--step", o.step, "Animation step to render")->capture_default_str();
  app.add_option("--rotate", o.rotate, "View rotation about X, Y, Z in degrees")->expected(3)->capture_default_str();
  app.add_option("--scale", o.scale, "Orthographic zoom (1: the bounding sphere fills the view)")
      ->capture_default_str();
  app.add_option("--size", o.size, "Viewport WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--region", o.region,
                 "Draw only the rectangle X,Y,W,H of the --size view (pixels, 0,0 the top left): its pixels are "
                 "those of the whole frame (pvtc reduce writes such views)");
  app.add_option("--slices", o.slices, "View-aligned slices (0: the volume's diagonal in voxels)")
      ->capture_default_str();
  app.add_option("--tf", o.tf, "Transfer function: a preset (" + presets + ") or a JSON file")->capture_default_str();
  app.add_option("--layers", o.layers, "PVTC/E-PVTC layer interpolation: fixed8 (as hardware trilinear) or float")
      ->capture_default_str()
      ->check(CLI::IsMember({"fixed8", "float"}));
  app.add_option("--ccc", o.ccc, "E-PVTC correction formula: exact or thesis (default: the file's)")
      ->check(CLI::IsMember({"exact", "thesis"}));
}

std::pair<uint32_t, uint32_t> parse_size(const std::string& s) {
  unsigned w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0)
    throw UsageError("--size must be WIDTHxHEIGHT, e.g. 512x512 (got '" + s + "')");
  return {w, h};
}

reference::Scene make_scene(const SceneOptions& o, const ContainerHeader& h, const std::string& input) {
  if (o.step >= h.steps)
    throw UsageError("--step " + std::to_string(o.step) + ": " + input + " has " + std::to_string(h.steps) + " steps");
  const auto [width, height] = parse_size(o.size);
  reference::SceneParams p;
  p.rotation_deg = {o.rotate[0], o.rotate[1], o.rotate[2]};
  p.scale = o.scale;
  p.width = width;
  p.height = height;
  p.slices = o.slices;
  p.layers = *reference::parse_layer_interpolation(o.layers);
  p.ccc = o.ccc.empty() ? h.encoding.ccc : *parse_ccc(o.ccc);
  p.step = o.step;
  if (!o.region.empty()) {
    unsigned x = 0, y = 0, w = 0, hh = 0;
    char extra = 0;
    if (std::sscanf(o.region.c_str(), "%u,%u,%u,%u%c", &x, &y, &w, &hh, &extra) != 4 || w == 0 || hh == 0 ||
        uint64_t(x) + w > width || uint64_t(y) + hh > height)
      throw UsageError("--region must be X,Y,W,H inside the " + o.size + " view, e.g. 10,20,8,8 (got '" + o.region +
                       "')");
    p.region = {x, height - y - hh, w, hh};  // the scene counts rows from the bottom
  }
  return reference::make_scene(h.extent, h.spacing, reference::resolve_transfer_function(o.tf), p);
}

}  // namespace pvtc::cli
