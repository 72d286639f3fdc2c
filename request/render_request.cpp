#include "request/render_request.h"

#include <cstdio>

#include "gpu/probe.h"
#include "util/error.h"

namespace pvtc::request {

RenderChoice choose(const RenderRequest& r) {
  RenderChoice c;
  c.renderer = parse_or_throw(kRendererNames, r.renderer, "renderer");
  c.texture = parse_or_throw(kTextureNames, r.texture, "texture");
  c.range = parse_or_throw(reference::kSliceRangeNames, r.slice_range, "slice_range");
  c.loop = parse_or_throw(reference::kPixelLoopNames, r.pixel_loop, "pixel_loop");
  c.ideal = parse_or_throw(reference::kIdealIntegrationNames, r.ideal, "ideal");
  if (r.without_defects && c.renderer != Renderer::Reference)
    throw FieldError("{without_defects} applies to {renderer=reference} only (the driver draws its defects)");
  if (c.texture == Texture::Vtc && c.renderer != Renderer::Gl)
    throw FieldError("{texture=vtc} applies to {renderer=gl} only (the reference models the 2D-array path)");
  return c;
}

std::pair<uint32_t, uint32_t> parse_size(const std::string& s, std::string_view field) {
  unsigned w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%ux%u%c", &w, &h, &extra) != 2 || w == 0 || h == 0)
    throw FieldError("{" + std::string(field) + "} must be WIDTHxHEIGHT, e.g. 512x512 (got '" + s + "')");
  return {w, h};
}

reference::SceneParams scene_params(const SceneRequest& s, const ContainerHeader& h, const std::string& input) {
  if (s.step >= h.steps)
    throw FieldError("{step} " + std::to_string(s.step) + ": " + input + " has " + std::to_string(h.steps) + " steps");
  reference::SceneParams p;
  p.rotation_deg = s.rotate;
  p.scale = s.scale;
  p.width = s.width;
  p.height = s.height;
  p.slices = s.slices;
  p.layers = parse_or_throw(reference::kLayerInterpolationNames, s.layers, "layers");
  p.ccc = s.ccc.empty() ? h.encoding.ccc : parse_or_throw(kCccNames, s.ccc, "ccc");
  p.step = s.step;
  return p;
}

reference::Scene make_scene(const reference::SceneParams& p, const SceneRequest& s, const ContainerHeader& h) {
  return reference::make_scene(h.extent, h.spacing, reference::resolve_transfer_function(s.tf), p);
}

const reference::DriverModel& reference_model(const std::string& name, const std::string& driver) {
  if (!name.empty()) return reference::driver_model(name);
  return gpu::default_model(gpu::parse_mesa_driver(driver));
}

reference::RenderOptions reference_options(const RenderRequest& r, const RenderChoice& c,
                                           const reference::Scene& scene) {
  reference::RenderOptions ro;
  ro.model = reference_model(r.reference_model, r.driver);
  if (r.without_defects) ro.model = ro.model.without_defects();
  reference::check_renders(ro.model, scene.width, scene.height);
  ro.range = c.range;
  ro.loop = c.loop;
  return ro;
}

reference::IdealOptions ideal_options(const RenderRequest& r, const RenderChoice& c) {
  reference::IdealOptions io;
  io.integration = c.ideal;
  io.march_step = r.march_step;
  return io;
}

}  // namespace pvtc::request
