#include "reference/filter_bounds.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pvtc::reference {
namespace {

uint32_t wrap_index(double i, uint32_t size, Wrap wrap) {
  if (wrap == Wrap::ClampToEdge) return uint32_t(std::clamp(i, 0.0, double(size) - 1.0));
  double m = std::fmod(i, double(size));
  if (m < 0) m += size;
  return uint32_t(m);
}

// Candidate texel-space positions u = s·size − 0.5 along one axis: the ends of the interval one weight
// quantum either side, and every texel centre inside it (where the piecewise-linear filter has its kinks).
std::vector<double> candidates(float s, uint32_t size, double quantum) {
  const double u = std::clamp(double(s) * size - 0.5, -1e7, 1e7);
  std::vector<double> out{u - quantum, u + quantum};
  for (double k = std::ceil(u - quantum); k < u + quantum; k += 1.0) out.push_back(k);
  return out;
}

double channel_at(const TextureView& t, int dims, const double u[3], uint32_t layer, Wrap wrap, int c) {
  double i0[3], w[3];
  for (int a = 0; a < 3; ++a) {
    i0[a] = std::floor(u[a]);
    w[a] = u[a] - i0[a];
  }
  const uint32_t size[3] = {t.width, t.height, t.depth};
  double sum = 0;
  for (int corner = 0; corner < (1 << dims); ++corner) {
    uint32_t idx[3] = {0, 0, layer};
    double weight = 1;
    for (int a = 0; a < dims; ++a) {
      const int bit = (corner >> a) & 1;
      idx[a] = wrap_index(i0[a] + bit, size[a], wrap);
      weight *= bit ? w[a] : 1 - w[a];
    }
    sum += weight * t.texel(idx[0], idx[1], idx[2])[c];
  }
  return sum;
}

}  // namespace

Texel FilterBounds::clamp(const Texel& t) const {
  Texel out;
  for (int c = 0; c < 4; ++c) out[c] = uint8_t(std::clamp<int>(t[c], std::max(lo[c], 0), std::min(hi[c], 255)));
  return out;
}

FilterBounds linear_filter_bounds(const TextureView& t, int dims, float s, float tc, float r, uint32_t layer, Wrap wrap,
                                  const FilterPrecision& p) {
  const double quantum = std::ldexp(1.0, -int(p.weight_bits));
  const float coord[3] = {s, tc, r};
  const uint32_t size[3] = {t.width, t.height, t.depth};
  std::vector<double> cand[3];
  for (int a = 0; a < 3; ++a) cand[a] = a < dims ? candidates(coord[a], size[a], quantum) : std::vector<double>{0.0};
  FilterBounds b;
  for (int c = 0; c < 4; ++c) {
    double lo = 1e9, hi = -1e9;
    for (double x : cand[0])
      for (double y : cand[1])
        for (double z : cand[2]) {
          const double u[3] = {x, y, z};
          const double v = channel_at(t, dims, u, layer, wrap, c);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
    // Any rounding of the exact value to 8 bits, then the model's colour threshold.
    b.lo[c] = int(std::floor(lo + 1e-9)) - int(p.color_threshold_lsb);
    b.hi[c] = int(std::ceil(hi - 1e-9)) + int(p.color_threshold_lsb);
  }
  return b;
}

}  // namespace pvtc::reference
