#include "reference/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.h"
#include "util/name_table.h"

namespace pvtc::reference {

namespace {
constexpr NameEntry<FramebufferFormat> kFramebufferFormatNames[] = {{FramebufferFormat::RGBA8, "rgba8"},
                                                                    {FramebufferFormat::RGBA16F, "rgba16f"},
                                                                    {FramebufferFormat::RGBA32F, "rgba32f"}};
}  // namespace

std::string_view to_string(FramebufferFormat f) { return name_in(kFramebufferFormatNames, f, "?"); }

std::optional<FramebufferFormat> parse_framebuffer_format(std::string_view name) {
  return value_in(kFramebufferFormatNames, name);
}

std::string_view to_string(LayerInterpolation l) { return name_in(kLayerInterpolationNames, l, "float"); }

std::optional<LayerInterpolation> parse_layer_interpolation(std::string_view name) {
  return value_in(kLayerInterpolationNames, name);
}

uint32_t default_slice_count(Extent3 v) {
  const double d = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
  return std::max<uint32_t>(1, uint32_t(std::ceil(d - 1e-9)));
}

double slice_spacing_ratio(Extent3 v, Spacing3 s, uint32_t slices) {
  const double wx = v.x * s.x, wy = v.y * s.y, wz = v.z * s.z;
  const double diameter = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double ds0 = std::min({s.x, s.y, s.z});
  return diameter / slices / ds0;
}

Scene make_scene(Extent3 volume, Spacing3 spacing, const TransferFunction& tf, const SceneParams& p) {
  if (volume.x == 0 || volume.y == 0 || volume.z == 0)
    throw UsageError("scene: the volume is empty (" + volume.to_string() + ")");
  for (double s : {spacing.x, spacing.y, spacing.z})
    if (!(s > 0) || !std::isfinite(s)) throw UsageError("scene: voxel spacing must be positive and finite");
  if (p.width == 0 || p.height == 0 || p.width > 16384 || p.height > 16384)
    throw UsageError("scene: the viewport must be 1..16384 pixels wide and high");
  if (!(p.scale > 0) || !std::isfinite(p.scale)) throw UsageError("scene: the scale must be positive");
  for (double r : p.rotation_deg)
    if (!std::isfinite(r)) throw UsageError("scene: rotation angles must be finite");
  if (tf.points.empty()) throw UsageError("scene: the transfer function has no control points");

  Scene s;
  s.volume = volume;
  s.spacing = spacing;
  s.rotation_deg = p.rotation_deg;
  s.scale = p.scale;
  s.width = s.view_width = p.width;
  s.height = s.view_height = p.height;
  if (p.region[2] != 0) {
    const auto& r = p.region;
    if (r[3] == 0 || uint64_t(r[0]) + r[2] > p.width || uint64_t(r[1]) + r[3] > p.height)
      throw UsageError("scene: the region " + std::to_string(r[2]) + "x" + std::to_string(r[3]) + " at " +
                       std::to_string(r[0]) + "," + std::to_string(r[1]) + " is not inside the " +
                       std::to_string(p.width) + "x" + std::to_string(p.height) + " viewport");
    s.region_x = r[0], s.region_y = r[1];
    s.width = r[2], s.height = r[3];
  }
  s.slices = p.slices ? p.slices : default_slice_count(volume);
  s.framebuffer = p.framebuffer;
  s.layers = p.layers;
  s.ccc = p.ccc;
  s.step = p.step;
  s.transfer = premultiply(opacity_correct(tabulate(tf), slice_spacing_ratio(volume, spacing, s.slices)));
  return s;
}

std::string Scene::to_string() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "volume %s spacing (%g, %g, %g), rotation (%g, %g, %g) deg, scale %g, viewport %ux%u, %u slices, "
                "framebuffer %s, layers %s, ccc %s, step %u",
                volume.to_string().c_str(), spacing.x, spacing.y, spacing.z, rotation_deg[0], rotation_deg[1],
                rotation_deg[2], scale, view_width, view_height, slices,
                std::string(reference::to_string(framebuffer)).c_str(),
                std::string(reference::to_string(layers)).c_str(), std::string(pvtc::to_string(ccc)).c_str(), step);
  std::string out = buf;
  if (width != view_width || height != view_height)
    out += ", region " + std::to_string(width) + "x" + std::to_string(height) + " at " + std::to_string(region_x) +
           "," + std::to_string(region_y) + " (from the bottom left)";
  return out;
}

}  // namespace pvtc::reference
