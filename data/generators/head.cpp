// A static head phantom in the manner of the 3D Shepp-Logan phantom (Shepp & Logan 1974; the 3D form of
// Kak & Slaney): additive ellipsoids for scalp, skull, brain, ventricles and small lesions, plus a
// smooth tissue texture and mild white noise inside the head. Coordinates are [-1,1] on every axis
// (voxel centres), y anterior-posterior, z inferior-superior.
#include <cmath>
#include <numbers>
#include <vector>

#include "data/generators/noise.h"
#include "data/generators/step_generator.h"

namespace pvtc::data {

namespace {

struct Ellipsoid {
  double cx, cy, cz;  // centre
  double ax, ay, az;  // semi-axes
  double phi_deg;     // rotation about z
  double value;       // added inside
};

// Semi-axes and centres of the classic 3D Shepp-Logan layout, with a scalp layer added outside the skull
// and the contrasts chosen for 8-bit rendering (bone 1.0, soft tissue 0.3, brain 0.2, CSF 0.0).
const Ellipsoid kParts[] = {
    {0, 0, 0, 0.72, 0.95, 0.85, 0, 0.3},            // scalp and soft tissue
    {0, 0, 0, 0.69, 0.92, 0.81, 0, 0.7},            // skull (outer surface)
    {0, -0.0184, 0, 0.6624, 0.874, 0.78, 0, -0.8},  // brain cavity (inner skull surface)
    {0.22, 0, 0, 0.11, 0.31, 0.22, -18, -0.2},      // right ventricle
    {-0.22, 0, 0, 0.16, 0.41, 0.28, 18, -0.2},      // left ventricle
    {0, 0.35, -0.15, 0.21, 0.25, 0.41, 0, 0.1},     // central structure
    {0, 0.1, 0.25, 0.046, 0.046, 0.05, 0, 0.1},     // lesions
    {0, -0.1, 0.25, 0.046, 0.046, 0.05, 0, 0.1},   {-0.08, -0.605, 0, 0.046, 0.023, 0.05, 0, 0.1},
    {0, -0.606, 0, 0.023, 0.023, 0.02, 0, 0.1},    {0.06, -0.605, 0, 0.023, 0.046, 0.02, 0, 0.1},
};

struct Prepared {
  double cx, cy, cz, c, s, inv_ax2, inv_ay2, inv_az2, value;
};

class Head final : public StepGenerator {
 public:
  Head(Extent3 size, uint64_t seed) : size_(size), seed_(uint32_t(seed ^ (seed >> 32))) {
    for (const auto& e : kParts) {
      double phi = e.phi_deg * std::numbers::pi / 180;
      parts_.push_back({e.cx, e.cy, e.cz, std::cos(phi), std::sin(phi), 1 / (e.ax * e.ax), 1 / (e.ay * e.ay),
                        1 / (e.az * e.az), e.value});
    }
  }

  void slice(uint32_t, uint32_t k, float* out) const override {
    const double z = coordinate(k, size_.z);
    for (uint32_t j = 0; j < size_.y; ++j) {
      const double y = coordinate(j, size_.y);
      for (uint32_t i = 0; i < size_.x; ++i) {
        const double x = coordinate(i, size_.x);
        double v = 0;
        for (const auto& p : parts_) {
          double dx = x - p.cx, dy = y - p.cy, dz = z - p.cz;
          double u = p.c * dx + p.s * dy, w = -p.s * dx + p.c * dy;
          if (u * u * p.inv_ax2 + w * w * p.inv_ay2 + dz * dz * p.inv_az2 <= 1) v += p.value;
        }
        if (v > 0) {  // inside the head: tissue texture and mild noise
          float texture = fbm(float(x * 6), float(y * 6), float(z * 6), seed_, 2);
          v += 0.03 * texture + 0.01 * hash_unit(int32_t(i), int32_t(j), int32_t(k), seed_ + 7u);
        }
        *out++ = float(v);
      }
    }
  }

 private:
  static double coordinate(uint32_t i, uint32_t n) { return -1.0 + (2.0 * i + 1.0) / n; }
  Extent3 size_;
  uint32_t seed_;
  std::vector<Prepared> parts_;
};

}  // namespace

std::unique_ptr<StepGenerator> make_head(Extent3 size, uint32_t, uint64_t seed) {
  return std::make_unique<Head>(size, seed);
}

}  // namespace pvtc::data
