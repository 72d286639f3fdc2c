// A time-varying analogue of the vortex data set (vorticity magnitude of a decaying turbulent flow):
// Lamb-Oseen vortex tubes, omega(r) = Gamma / (pi rc^2) exp(-r^2 / rc^2), along curved axes. Each tube
// runs along one coordinate axis with a centre line displaced by travelling waves whose amplitude grows
// (the axes bend and stretch), drifts, and has a core that spreads viscously, rc^2 = rc0^2 (1 + tau),
// so its peak vorticity decays. A co-rotating pair orbits and closes in until the two cores merge. The
// scalar is |sum of the tubes' vorticity vectors| (opposite tubes that cross partly cancel).
// Coordinates are isotropic, centred, in units of the largest side, so any size samples the same field;
// tau = t / (T - 1) runs 0..1 over the animation whatever the step count.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "data/generators/noise.h"
#include "data/generators/step_generator.h"

namespace pvtc::data {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Tube {
  int axis;               // the coordinate the tube runs along; b = axis+1, c = axis+2 (mod 3)
  double b0, c0;          // centre at tau = 0
  double vb, vc;          // drift over the animation
  double amp0, growth;    // wave amplitude at tau = 0 and its growth (bending, stretching)
  double k1, k2, w1, w2;  // wave numbers and angular velocities of the two transverse waves
  double ph1, ph2;
  double gamma;  // circulation (sign = sense of rotation)
  double rc0;    // initial core radius
  // A member of the merging pair orbits its partner at radius orbit0 (1 - 0.9 tau).
  double orbit0 = 0, orbit_phase = 0, orbit_turns = 0;
};

// Per step, per position along the tube's axis: everything the voxel loop needs.
struct Station {
  float cb, cc;         // centre line
  float tx, ty, tz;     // unit tangent times the peak vorticity
  float inv_rc2, cut2;  // 1/rc^2 and the squared radius beyond which the tube is ignored (3 rc)
};

class Vortex final : public StepGenerator {
 public:
  Vortex(Extent3 size, uint32_t steps, uint64_t seed) : size_(size), steps_(steps) {
    const uint32_t n[3] = {size.x, size.y, size.z};
    scale_ = 1.0 / std::max({size.x, size.y, size.z});
    for (int a = 0; a < 3; ++a) half_[a] = 0.5 * n[a] * scale_;
    ParamRng rng(seed * 0x9E3779B97F4A7C15ull + 0x51ED270B27A1F4C3ull);
    noise_seed_ = uint32_t(rng.next());
    for (int i = 0; i < 7; ++i) {
      Tube t;
      t.axis = i % 3;
      t.b0 = rng.uniform(-0.6, 0.6) * half_[(t.axis + 1) % 3];
      t.c0 = rng.uniform(-0.6, 0.6) * half_[(t.axis + 2) % 3];
      t.vb = rng.uniform(-0.12, 0.12);
      t.vc = rng.uniform(-0.12, 0.12);
      t.amp0 = rng.uniform(0.02, 0.06);
      t.growth = rng.uniform(0.8, 2.0);
      t.k1 = kTwoPi * rng.uniform(0.8, 2.2);
      t.k2 = kTwoPi * rng.uniform(0.8, 2.2);
      t.w1 = rng.uniform(-5, 5);
      t.w2 = rng.uniform(-5, 5);
      t.ph1 = rng.uniform(0, kTwoPi);
      t.ph2 = rng.uniform(0, kTwoPi);
      t.gamma = (rng.next() & 1 ? 1 : -1) * rng.uniform(0.7, 1.3);
      t.rc0 = rng.uniform(0.025, 0.045);
      tubes_.push_back(t);
    }
    // The merging pair: two co-rotating tubes along z around a common centre.
    const double mb = rng.uniform(-0.15, 0.15), mc = rng.uniform(-0.15, 0.15);
    const double orbit = rng.uniform(0.09, 0.12), phase = rng.uniform(0, kTwoPi);
    const double gamma = (rng.next() & 1 ? 1 : -1) * 1.2;
    for (int m = 0; m < 2; ++m) {
      Tube t{};
      t.axis = 2;
      t.b0 = mb;
      t.c0 = mc;
      t.amp0 = 0.015;
      t.growth = 1.0;
      t.k1 = kTwoPi * 1.1;
      t.k2 = kTwoPi * 0.9;
      t.w1 = 2;
      t.w2 = -2;
      t.gamma = gamma;
      t.rc0 = 0.035;
      t.orbit0 = orbit;
      t.orbit_phase = phase + m * std::numbers::pi;
      t.orbit_turns = 0.75;
      tubes_.push_back(t);
    }
    stations_.resize(tubes_.size());
  }

  void begin_step(uint32_t t) override {
    const double tau = normalised_time(t, steps_);
    const uint32_t n[3] = {size_.x, size_.y, size_.z};
    for (size_t ti = 0; ti < tubes_.size(); ++ti) {
      const Tube& tube = tubes_[ti];
      const int a = tube.axis, b = (a + 1) % 3, c = (a + 2) % 3;
      std::vector<Station>& st = stations_[ti];
      st.resize(n[a]);
      const double amp = tube.amp0 * (1 + tube.growth * tau);
      const double rc2_base = tube.rc0 * tube.rc0 * (1 + tau);  // viscous spreading
      double ob = 0, oc = 0;
      if (tube.orbit0 > 0) {
        double r = tube.orbit0 * (1 - 0.9 * tau), ang = tube.orbit_phase + kTwoPi * tube.orbit_turns * tau;
        ob = r * std::cos(ang);
        oc = r * std::sin(ang);
      }
      for (uint32_t i = 0; i < n[a]; ++i) {
        const double s = coordinate(i, a);
        const double arg1 = tube.k1 * s + tube.w1 * tau + tube.ph1, arg2 = tube.k2 * s + tube.w2 * tau + tube.ph2;
        Station& q = st[i];
        q.cb = float(tube.b0 + tube.vb * tau + ob + amp * std::sin(arg1));
        q.cc = float(tube.c0 + tube.vc * tau + oc + amp * std::cos(arg2));
        // Stretching thins the core where the tube is pulled; the circulation varies a little along it.
        const double stretch = 1 - 0.3 * std::sin(2 * arg1 + 1.3 * tau);
        const double rc2 = rc2_base * stretch;
        const double wobble = 1 + 0.3 * value_noise(float(s * 5 + ti * 17.0), float(tau * 3), float(ti), noise_seed_);
        const double peak = tube.gamma * wobble / (std::numbers::pi * rc2);
        double tangent[3];
        tangent[a] = 1;
        tangent[b] = amp * tube.k1 * std::cos(arg1);
        tangent[c] = -amp * tube.k2 * std::sin(arg2);
        const double norm = std::sqrt(tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2]);
        q.tx = float(peak * tangent[0] / norm);
        q.ty = float(peak * tangent[1] / norm);
        q.tz = float(peak * tangent[2] / norm);
        q.inv_rc2 = float(1 / rc2);
        q.cut2 = float(9 * rc2);
      }
    }
  }

  // Each tube adds its vorticity only inside 3 core radii of its centre line, so the slice visits, per
  // tube, just the voxels in that range (per row or column of the slice), in the same tube order for
  // every voxel.
  void slice(uint32_t, uint32_t k, float* out) const override {
    const uint32_t nx = size_.x, ny = size_.y;
    // Reused per thread: a fresh buffer per slice would be mmap'ed and page-faulted every time.
    thread_local std::vector<float> w;
    w.assign(3 * size_t(nx) * ny, 0.0f);
    float* wx = w.data();
    float* wy = wx + size_t(nx) * ny;
    float* wz = wy + size_t(nx) * ny;
    const float z = float(coordinate(k, 2));
    auto add = [&](const Station& q, uint32_t i, uint32_t j, float r2) {
      const float e = std::exp(-r2 * q.inv_rc2);
      const size_t v = size_t(j) * nx + i;
      wx[v] += e * q.tx;
      wy[v] += e * q.ty;
      wz[v] += e * q.tz;
    };
    for (size_t ti = 0; ti < tubes_.size(); ++ti) {
      const std::vector<Station>& st = stations_[ti];
      switch (tubes_[ti].axis) {
        case 2: {  // along z: a disc around (cb, cc) = (x, y) in this slice
          const Station& q = st[k];
          auto [j0, j1] = index_range(q.cc, q.cut2, 1);
          auto [i0, i1] = index_range(q.cb, q.cut2, 0);
          for (uint32_t j = j0; j < j1; ++j) {
            const float dy = float(coordinate(j, 1)) - q.cc;
            for (uint32_t i = i0; i < i1; ++i) {
              const float dx = float(coordinate(i, 0)) - q.cb, r2 = dx * dx + dy * dy;
              if (r2 < q.cut2) add(q, i, j, r2);
            }
          }
          break;
        }
        case 0: {  // along x: centre (cb, cc) = (y, z) per column i
          for (uint32_t i = 0; i < nx; ++i) {
            const Station& q = st[i];
            const float dz = z - q.cc;
            if (dz * dz >= q.cut2) continue;
            auto [j0, j1] = index_range(q.cb, q.cut2 - dz * dz, 1);
            for (uint32_t j = j0; j < j1; ++j) {
              const float dy = float(coordinate(j, 1)) - q.cb, r2 = dy * dy + dz * dz;
              if (r2 < q.cut2) add(q, i, j, r2);
            }
          }
          break;
        }
        default: {  // along y: centre (cb, cc) = (z, x) per row j
          for (uint32_t j = 0; j < ny; ++j) {
            const Station& q = st[j];
            const float dz = z - q.cb;
            if (dz * dz >= q.cut2) continue;
            auto [i0, i1] = index_range(q.cc, q.cut2 - dz * dz, 0);
            for (uint32_t i = i0; i < i1; ++i) {
              const float dx = float(coordinate(i, 0)) - q.cc, r2 = dx * dx + dz * dz;
              if (r2 < q.cut2) add(q, i, j, r2);
            }
          }
          break;
        }
      }
    }
    for (size_t v = 0; v < size_t(nx) * ny; ++v) out[v] = std::sqrt(wx[v] * wx[v] + wy[v] * wy[v] + wz[v] * wz[v]);
  }

 private:
  double coordinate(uint32_t i, int axis) const { return (i + 0.5) * scale_ - half_[axis]; }

  // The voxel indices along `axis` whose coordinate lies within sqrt(r2) of c (a superset by one voxel
  // each side; the caller tests the exact distance).
  std::pair<uint32_t, uint32_t> index_range(float c, float r2, int axis) const {
    const uint32_t n = axis == 0 ? size_.x : axis == 1 ? size_.y : size_.z;
    const double r = std::sqrt(std::max(0.0f, r2));
    const double lo = std::floor((c - r + half_[axis]) / scale_ - 0.5) - 1;
    const double hi = std::ceil((c + r + half_[axis]) / scale_ - 0.5) + 2;
    return {uint32_t(std::clamp(lo, 0.0, double(n))), uint32_t(std::clamp(hi, 0.0, double(n)))};
  }

  Extent3 size_;
  uint32_t steps_;
  double scale_ = 1, half_[3] = {};
  uint32_t noise_seed_ = 0;
  std::vector<Tube> tubes_;
  std::vector<std::vector<Station>> stations_;
};

}  // namespace

std::unique_ptr<StepGenerator> make_vortex(Extent3 size, uint32_t steps, uint64_t seed) {
  return std::make_unique<Vortex>(size, steps, seed);
}

}  // namespace pvtc::data
