#include "cli/scene_options.h"

#include <cstdio>

#include "reference/transfer_function.h"
#include "util/error.h"
#include "util/name_table.h"

namespace pvtc::cli {

void add_scene_options(CLI::App& app, SceneOptions& o) {
  std::string presets;
  for (const auto& n : reference::transfer_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  app.add_option("--step", o.step, "Animation step to render")->capture_default_str();
  app.add_option("--rotate", o.rotation, "View rotation about X, Y, Z in degrees")->expected(3)->capture_default_str();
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
      ->check(CLI::IsMember(name_list(reference::kLayerInterpolationNames)));
  app.add_option("--ccc", o.ccc, "E-PVTC correction formula: " + names_of(kCccNames) + " (default: the file's)")
      ->check(CLI::IsMember(name_list(kCccNames)));
}

reference::Scene make_scene(const SceneOptions& o, const ContainerHeader& h, const std::string& input) {
  request::SceneRequest s = o;
  s.rotate = {o.rotation[0], o.rotation[1], o.rotation[2]};
  reference::SceneParams p = request::scene_params(s, h, input);
  const auto [width, height] = request::parse_size(o.size);
  p.width = width;
  p.height = height;
  if (!o.region.empty()) {
    unsigned x = 0, y = 0, w = 0, hh = 0;
    char extra = 0;
    if (std::sscanf(o.region.c_str(), "%u,%u,%u,%u%c", &x, &y, &w, &hh, &extra) != 4 || w == 0 || hh == 0 ||
        uint64_t(x) + w > width || uint64_t(y) + hh > height)
      throw UsageError("--region must be X,Y,W,H inside the " + o.size + " view, e.g. 10,20,8,8 (got '" + o.region +
                       "')");
    p.region = {x, height - y - hh, w, hh};  // the scene counts rows from the bottom
  }
  return request::make_scene(p, s, h);
}

}  // namespace pvtc::cli
