#include "data/generators/marschner_lobb.h"

#include <cmath>
#include <numbers>

#include "data/generators/step_generator.h"

namespace pvtc::data {

double marschner_lobb(double x, double y, double z, double fm, double alpha) {
  const double pi = std::numbers::pi;
  double r = std::sqrt(x * x + y * y);
  double rho_r = std::cos(2 * pi * fm * std::cos(pi * r / 2));
  return (1 - std::sin(pi * z / 2) + alpha * (1 + rho_r)) / (2 * (1 + alpha));
}

double marschner_lobb_coordinate(unsigned i, unsigned n) { return n > 1 ? -1.0 + 2.0 * i / (n - 1) : 0.0; }

namespace {

class MarschnerLobb final : public StepGenerator {
 public:
  explicit MarschnerLobb(Extent3 size) : size_(size) {}
  void slice(uint32_t, uint32_t z, float* out) const override {
    const double pz = marschner_lobb_coordinate(z, size_.z);
    for (uint32_t j = 0; j < size_.y; ++j) {
      const double py = marschner_lobb_coordinate(j, size_.y);
      for (uint32_t i = 0; i < size_.x; ++i)
        *out++ = float(marschner_lobb(marschner_lobb_coordinate(i, size_.x), py, pz));
    }
  }

 private:
  Extent3 size_;
};

}  // namespace

std::unique_ptr<StepGenerator> make_marschner_lobb(Extent3 size, uint32_t, uint64_t) {
  return std::make_unique<MarschnerLobb>(size);
}

}  // namespace pvtc::data
