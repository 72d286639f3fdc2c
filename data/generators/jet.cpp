// A turbulent-jet analogue: a round plume issuing along +x from a nozzle at x = 0, spreading linearly
// (width sigma = 0.035 + 0.13 x, x in units of the length along x) with a centre-line value that decays
// downstream, a front that advances through the box during the first three quarters of the animation,
// and a slowly flapping axis. Its fine structure is multi-octave value noise frozen in the flow and
// advected downstream (Taylor's hypothesis), scaled with the local width so eddies grow as they travel;
// the turbulence intensity rises from a laminar core near the nozzle to full strength downstream, and the
// noise both modulates the value and roughens the plume's edge.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "data/generators/noise.h"
#include "data/generators/step_generator.h"

namespace pvtc::data {

namespace {

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

class Jet final : public StepGenerator {
 public:
  Jet(Extent3 size, uint32_t steps, uint64_t seed)
      : size_(size), steps_(steps), seed_(uint32_t(seed * 0x9E3779B97F4A7C15ull >> 32) ^ uint32_t(seed)) {
    ParamRng rng(seed ^ 0xA0761D6478BD642Full);
    flap_phase_ = rng.uniform(0, 2 * std::numbers::pi);
    flap_amp_ = rng.uniform(0.02, 0.04);
    noise_offset_ = float(rng.uniform(0, 1000));
  }

  // Everything that depends only on x and the time is computed once per step, per column.
  void begin_step(uint32_t t) override {
    const double tau = normalised_time(t, steps_);
    const double front = 0.1 + 1.2 * tau;
    columns_.resize(size_.x);
    for (uint32_t i = 0; i < size_.x; ++i) {
      const double x = (i + 0.5) / size_.x;
      Column& c = columns_[i];
      c.mask = smoothstep(0, 0.08, front - x);
      const double sigma = 0.035 + 0.13 * x;
      c.inv_two_sigma2 = 1 / (2 * sigma * sigma);
      // The axis flaps: a helical displacement travelling downstream, growing with x.
      const double ang = 2 * std::numbers::pi * (1.5 * tau - 1.2 * x) + flap_phase_;
      c.axis_y = flap_amp_ * x * std::sin(ang);
      c.axis_z = flap_amp_ * x * std::cos(ang);
      c.intensity = 0.25 + 0.75 * smoothstep(0.05, 0.45, x);
      c.eddy = 0.6 / sigma;  // noise frequency: eddies scale with the plume's width
      c.noise_x = float((x - 0.8 * tau) * c.eddy) + noise_offset_;
      c.centre = 1 / (1 + 1.5 * x);
    }
  }

  void slice(uint32_t, uint32_t k, float* out) const override {
    const double inv_len = 1.0 / size_.x;
    const double z = (k + 0.5 - 0.5 * size_.z) * inv_len;
    for (uint32_t j = 0; j < size_.y; ++j) {
      const double y = (j + 0.5 - 0.5 * size_.y) * inv_len;
      for (uint32_t i = 0; i < size_.x; ++i) out[i] = float(value(columns_[i], y, z));
      out += size_.x;
    }
  }

 private:
  struct Column {
    double mask, inv_two_sigma2, axis_y, axis_z, intensity, eddy, centre;
    float noise_x;
  };

  double value(const Column& c, double y, double z) const {
    if (c.mask <= 0) return 0;
    const double dy = y - c.axis_y, dz = z - c.axis_z;
    const double q2 = (dy * dy + dz * dz) * c.inv_two_sigma2;
    if (q2 > 15.2) return 0;  // beyond 5.5 sigma the value is below 1e-3 of the centre line
    // fbm's sum of octaves rarely nears ±1: stretch it for contrast.
    const double n =
        std::clamp(1.6 * fbm(c.noise_x, float(dy * c.eddy), float(dz * c.eddy), seed_, 3, 0.6f), -1.0, 1.0);
    const double v = c.mask * c.centre * std::exp(-q2 * (1 - 0.5 * c.intensity * n)) * (1 + 0.8 * c.intensity * n);
    return std::max(v, 0.0);
  }

  Extent3 size_;
  uint32_t steps_;
  uint32_t seed_;
  double flap_phase_ = 0, flap_amp_ = 0;
  float noise_offset_ = 0;
  std::vector<Column> columns_;
};

}  // namespace

std::unique_ptr<StepGenerator> make_jet(Extent3 size, uint32_t steps, uint64_t seed) {
  return std::make_unique<Jet>(size, steps, seed);
}

}  // namespace pvtc::data
