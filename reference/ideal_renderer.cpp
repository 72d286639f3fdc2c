#include "reference/ideal_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "reference/slice_geometry.h"
#include "util/error.h"

namespace pvtc::reference {

std::array<double, 4> evaluate_transfer(const TransferFunction& tf, double v) {
  const auto& pts = tf.points;
  size_t hi = 0;
  while (hi < pts.size() && pts[hi].value <= v) ++hi;  // as tabulate(): equal values, the later point wins
  const ControlPoint& c = hi == 0 ? pts.front() : pts[std::min(hi, pts.size()) - 1];
  if (hi == 0 || hi == pts.size()) return {c.r, c.g, c.b, c.alpha};
  const ControlPoint& a = pts[hi - 1];
  const ControlPoint& b = pts[hi];
  const double t = (v - a.value) / (b.value - a.value);
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b), a.alpha + t * (b.alpha - a.alpha)};
}

namespace {

struct Volume {
  const float* data;
  Extent3 e;
  double lo, scale;  // v8 = (x − lo) · scale

  double at(int64_t i, int64_t j, int64_t k) const {
    i = std::clamp<int64_t>(i, 0, e.x - 1);
    j = std::clamp<int64_t>(j, 0, e.y - 1);
    k = std::clamp<int64_t>(k, 0, e.z - 1);
    return data[e.index(uint32_t(i), uint32_t(j), uint32_t(k))];
  }
  // Trilinear in double at normalised coordinate v (texel centres at (i + 0.5) / size, CLAMP_TO_EDGE),
  // on the 8-bit scale of the transfer function.
  double value(const std::array<double, 3>& v) const {
    double u[3], w[3];
    int64_t i0[3];
    const uint32_t size[3] = {e.x, e.y, e.z};
    for (int a = 0; a < 3; ++a) {
      u[a] = v[a] * size[a] - 0.5;
      const double f = std::floor(u[a]);
      i0[a] = int64_t(f);
      w[a] = u[a] - f;
    }
    double r = 0;
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
      const double wt = (dx ? w[0] : 1 - w[0]) * (dy ? w[1] : 1 - w[1]) * (dz ? w[2] : 1 - w[2]);
      if (wt != 0) r += wt * at(i0[0] + dx, i0[1] + dy, i0[2] + dz);
    }
    return (r - lo) * scale;
  }
};

// Premultiplied "over" of one sample with opacity corrected for `ratio` = Δs/Δs₀.
void composite(const TransferFunction& tf, double v8, double ratio, std::array<double, 4>& dst) {
  const auto c = evaluate_transfer(tf, v8);
  const double a = 1 - std::pow(1 - std::clamp(c[3], 0.0, 1.0), ratio);
  for (int i = 0; i < 3; ++i) dst[i] = std::clamp(c[i], 0.0, 1.0) * a + (1 - a) * dst[i];
  dst[3] = a + (1 - a) * dst[3];
}

bool inside(const std::array<double, 3>& v) {
  return v[0] >= 0 && v[0] <= 1 && v[1] >= 0 && v[1] <= 1 && v[2] >= 0 && v[2] <= 1;
}

}  // namespace

std::vector<double> render_ideal(const Scene& scene, const TransferFunction& tf, std::span<const float> step,
                                 const ValueRange& range, const IdealOptions& opt) {
  if (step.size() != scene.volume.voxels())
    throw std::invalid_argument("render_ideal: " + std::to_string(step.size()) + " voxels for a " +
                                scene.volume.to_string() + " scene");
  if (tf.points.empty()) throw UsageError("render_ideal: the transfer function has no control points");
  if (opt.integration == IdealIntegration::RayMarch && !(opt.march_step > 0 && opt.march_step <= 16))
    throw UsageError("the ray-marching step must be in (0, 16] voxel spacings");
  const SliceGeometry g = slice_geometry(scene);
  const Extent3 e = scene.volume;
  const std::array<double, 3> wsize{e.x * scene.spacing.x, e.y * scene.spacing.y, e.z * scene.spacing.z};
  const double ds0 = std::min({scene.spacing.x, scene.spacing.y, scene.spacing.z});
  const Volume vol{step.data(), e, range.min, range.max > range.min ? 255.0 / (range.max - range.min) : 0.0};
  const auto& R = g.rotation;
  // v(ex, ey, ez) = Rᵀ·(ex, ey, ez) / W + 0.5.
  auto to_volume = [&](double ex, double ey, double ez) {
    std::array<double, 3> v;
    for (int a = 0; a < 3; ++a) v[a] = (R[a] * ex + R[3 + a] * ey + R[6 + a] * ez) / wsize[a] + 0.5;
    return v;
  };
  const uint32_t n = std::max<uint32_t>(1, scene.slices);
  const double slice_ratio = slice_spacing_ratio(e, scene.spacing, n);
  std::vector<double> img(size_t(scene.width) * scene.height * 4, 0.0);
  tbb::parallel_for(uint32_t(0), scene.height, [&](uint32_t py) {
    for (uint32_t px = 0; px < scene.width; ++px) {
      const double ex = -g.half_width + (scene.region_x + px + 0.5) * (2 * g.half_width / scene.view_width);
      const double ey = -g.half_height + (scene.region_y + py + 0.5) * (2 * g.half_height / scene.view_height);
      std::array<double, 4> dst{0, 0, 0, 0};
      if (opt.integration == IdealIntegration::Slices) {
        for (uint32_t k = 0; k < n; ++k) {
          const double depth = -g.radius + (k + 0.5) * (2 * g.radius / n);
          const auto v = to_volume(ex, ey, depth);
          if (inside(v)) composite(tf, vol.value(v), slice_ratio, dst);
        }
      } else {
        // Where the ray v(z) = c + z·d, z the eye depth, is inside the box (slab test), back to front.
        const auto c = to_volume(ex, ey, 0);
        const auto d1 = to_volume(0, 0, 1);
        double z0 = -g.radius, z1 = g.radius;
        for (int a = 0; a < 3; ++a) {
          const double d = d1[a] - 0.5;
          if (d == 0) {
            if (c[a] < 0 || c[a] > 1) z1 = z0 - 1;
            continue;
          }
          double t0 = (0 - c[a]) / d, t1 = (1 - c[a]) / d;
          if (t0 > t1) std::swap(t0, t1);
          z0 = std::max(z0, t0);
          z1 = std::min(z1, t1);
        }
        if (z1 > z0) {
          const double h = opt.march_step * ds0;
          const uint64_t m = std::max<uint64_t>(1, uint64_t(std::ceil((z1 - z0) / h)));
          const double hs = (z1 - z0) / double(m);
          for (uint64_t i = 0; i < m; ++i) {
            const double z = z0 + (double(i) + 0.5) * hs;
            auto v = to_volume(ex, ey, z);
            for (auto& x : v) x = std::clamp(x, 0.0, 1.0);  // rounding at the faces
            composite(tf, vol.value(v), hs / ds0, dst);
          }
        }
      }
      std::copy(dst.begin(), dst.end(), img.begin() + (size_t(py) * scene.width + px) * 4);
    }
  });
  return img;
}

std::vector<uint8_t> to_rgba8(const std::vector<double>& rgba) {
  std::vector<uint8_t> out(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) out[i] = uint8_t(std::lround(std::clamp(rgba[i], 0.0, 1.0) * 255.0));
  return out;
}

}  // namespace pvtc::reference
