#include "reference/slice_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pvtc::reference {
namespace {

using Mat3 = std::array<double, 9>;

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}

Mat3 rotation(int axis, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  switch (axis) {
    case 0:
      return {1, 0, 0, 0, c, -s, 0, s, c};
    case 1:
      return {c, 0, s, 0, 1, 0, -s, 0, c};
    default:
      return {c, -s, 0, s, c, 0, 0, 0, 1};
  }
}

// v = R^T · e / W + offset, in double.
std::array<double, 3> to_volume(const Mat3& r, const std::array<double, 3>& e, const std::array<double, 3>& w,
                                double offset) {
  std::array<double, 3> v{};
  for (int a = 0; a < 3; ++a) v[a] = (r[a] * e[0] + r[3 + a] * e[1] + r[6 + a] * e[2]) / w[a] + offset;
  return v;
}

Vec3f to_float(const std::array<double, 3>& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

}  // namespace

SliceGeometry slice_geometry(const Scene& scene) {
  SliceGeometry g;
  g.rotation = mul(rotation(2, scene.rotation_deg[2]),
                   mul(rotation(1, scene.rotation_deg[1]), rotation(0, scene.rotation_deg[0])));
  const std::array<double, 3> w{scene.volume.x * scene.spacing.x, scene.volume.y * scene.spacing.y,
                                scene.volume.z * scene.spacing.z};
  g.radius = 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  // The view is framed for the whole viewport; a region draws part of it, from its own lower-left corner.
  const double vw = scene.view_width, vh = scene.view_height;
  const double shorter = std::min(vw, vh);
  g.half_width = g.radius / scene.scale * (vw / shorter);
  g.half_height = g.radius / scene.scale * (vh / shorter);
  g.du = to_float(to_volume(g.rotation, {2 * g.half_width / vw, 0, 0}, w, 0));
  g.dv = to_float(to_volume(g.rotation, {0, 2 * g.half_height / vh, 0}, w, 0));
  const double left = -g.half_width + scene.region_x * (2 * g.half_width / vw);
  const double bottom = -g.half_height + scene.region_y * (2 * g.half_height / vh);
  const uint32_t n = std::max<uint32_t>(1, scene.slices);
  for (uint32_t k = 0; k < n; ++k) {
    const double depth = -g.radius + (k + 0.5) * (2 * g.radius / n);
    g.slices.push_back({to_float(to_volume(g.rotation, {left, bottom, depth}, w, 0.5))});
  }
  for (int a = 0; a < 3; ++a) {
    const double m = std::max(std::abs(double(g.slices.front().base[a])), std::abs(double(g.slices.back().base[a]))) +
                     double(scene.width) * std::abs(double(g.du[a])) + double(scene.height) * std::abs(double(g.dv[a]));
    g.coord_error[a] = 8 * std::ldexp(m, -24);  // six roundings, with room to spare
  }
  return g;
}

}  // namespace pvtc::reference
