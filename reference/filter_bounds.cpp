#include "reference/filter_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>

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
// The interval is 2^(1 − weight_bits) texels wide, so it holds at most a few centres: no allocation.
struct Candidates {
  std::array<double, 8> u{};
  int n = 0;
};

Candidates candidates(float s, uint32_t size, double quantum) {
  const double u = std::clamp(double(s) * size - 0.5, -1e7, 1e7);
  Candidates c;
  c.u[c.n++] = u - quantum;
  c.u[c.n++] = u + quantum;
  for (double k = std::ceil(u - quantum); k < u + quantum && c.n < int(c.u.size()); k += 1.0) c.u[c.n++] = k;
  return c;
}

// The exact filter at texel position u, every channel at once.
std::array<double, 4> filter_at(const TextureView& t, int dims, const double u[3], uint32_t layer, Wrap wrap) {
  double i0[3], w[3];
  for (int a = 0; a < 3; ++a) {
    i0[a] = std::floor(u[a]);
    w[a] = u[a] - i0[a];
  }
  const uint32_t size[3] = {t.width, t.height, t.depth};
  std::array<double, 4> sum{};
  for (int corner = 0; corner < (1 << dims); ++corner) {
    uint32_t idx[3] = {0, 0, layer};
    double weight = 1;
    for (int a = 0; a < dims; ++a) {
      const int bit = (corner >> a) & 1;
      idx[a] = wrap_index(i0[a] + bit, size[a], wrap);
      weight *= bit ? w[a] : 1 - w[a];
    }
    const Texel k = t.texel(idx[0], idx[1], idx[2]);
    for (int c = 0; c < 4; ++c) sum[size_t(c)] += weight * k[size_t(c)];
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
  Candidates cand[3];
  for (int a = 0; a < 3; ++a) {
    if (a < dims) {
      cand[a] = candidates(coord[a], size[a], quantum);
    } else {
      cand[a].n = 1;  // u = 0: the one slice or layer
    }
  }
  std::array<double, 4> lo, hi;
  lo.fill(1e9);
  hi.fill(-1e9);
  for (int i = 0; i < cand[0].n; ++i)
    for (int j = 0; j < cand[1].n; ++j)
      for (int k = 0; k < cand[2].n; ++k) {
        const double u[3] = {cand[0].u[size_t(i)], cand[1].u[size_t(j)], cand[2].u[size_t(k)]};
        const std::array<double, 4> v = filter_at(t, dims, u, layer, wrap);
        for (size_t c = 0; c < 4; ++c) {
          lo[c] = std::min(lo[c], v[c]);
          hi[c] = std::max(hi[c], v[c]);
        }
      }
  FilterBounds b;
  for (size_t c = 0; c < 4; ++c) {
    // Any rounding of the exact value to 8 bits, then the model's colour threshold.
    b.lo[c] = int(std::floor(lo[c] + 1e-9)) - int(p.color_threshold_lsb);
    b.hi[c] = int(std::ceil(hi[c] - 1e-9)) + int(p.color_threshold_lsb);
  }
  return b;
}

}  // namespace pvtc::reference
