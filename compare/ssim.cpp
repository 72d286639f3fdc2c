#include "compare/ssim.h"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace pvtc::compare {

namespace {

constexpr int kTaps = 2 * kSsimRadius + 1;

std::array<double, kTaps> gaussian_weights() {
  std::array<double, kTaps> w{};
  double sum = 0;
  for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
    w[size_t(k + kSsimRadius)] = std::exp(-0.5 * double(k * k) / (kSsimSigma * kSsimSigma));
    sum += w[size_t(k + kSsimRadius)];
  }
  for (double& v : w) v /= sum;
  return w;
}

}  // namespace

bool ssim_defined(int width, int height) { return width >= kTaps && height >= kTaps; }

double ssim_channel(const ConstImageView& a, const ConstImageView& b, int c) {
  if (!ssim_defined(a.width, a.height)) return std::numeric_limits<double>::quiet_NaN();
  static const std::array<double, kTaps> g = gaussian_weights();
  const int w = a.width, h = a.height, r = kSsimRadius;
  const int ow = w - 2 * r;  // valid centres per row
  const double sa = to_lsb(a.type), sb = to_lsb(b.type);

  // Horizontal pass over every row, for the valid columns only: the five local sums a, b, a², b², ab.
  enum { kA, kB, kAA, kBB, kAB, kMaps };
  std::vector<double> hsum(size_t(kMaps) * size_t(ow) * size_t(h));
  auto at = [&](int map, int x, int y) -> double& {
    return hsum[(size_t(map) * size_t(h) + size_t(y)) * size_t(ow) + size_t(x)];
  };
  std::vector<double> ra(static_cast<size_t>(w)), rb(static_cast<size_t>(w));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      ra[size_t(x)] = double(a.at(x, y, c)) * sa;
      rb[size_t(x)] = double(b.at(x, y, c)) * sb;
    }
    for (int x = 0; x < ow; ++x) {
      double s[kMaps] = {0, 0, 0, 0, 0};
      for (int k = 0; k < kTaps; ++k) {
        const double va = ra[size_t(x + k)], vb = rb[size_t(x + k)], wk = g[size_t(k)];
        s[kA] += wk * va;
        s[kB] += wk * vb;
        s[kAA] += wk * (va * va);
        s[kBB] += wk * (vb * vb);
        s[kAB] += wk * (va * vb);
      }
      for (int m = 0; m < kMaps; ++m) at(m, x, y) = s[m];
    }
  }

  // Vertical pass for the valid rows, then the SSIM of each valid window.
  const double c1 = (kSsimK1 * kSsimPeak) * (kSsimK1 * kSsimPeak);
  const double c2 = (kSsimK2 * kSsimPeak) * (kSsimK2 * kSsimPeak);
  double total = 0;
  for (int y = r; y < h - r; ++y) {
    for (int x = 0; x < ow; ++x) {
      double s[kMaps] = {0, 0, 0, 0, 0};
      for (int k = 0; k < kTaps; ++k)
        for (int m = 0; m < kMaps; ++m) s[m] += g[size_t(k)] * at(m, x, y - r + k);
      const double mu_a = s[kA], mu_b = s[kB];
      const double var_a = s[kAA] - mu_a * mu_a;
      const double var_b = s[kBB] - mu_b * mu_b;
      const double cov = s[kAB] - mu_a * mu_b;
      total += ((2 * mu_a * mu_b + c1) * (2 * cov + c2)) / ((mu_a * mu_a + mu_b * mu_b + c1) * (var_a + var_b + c2));
    }
  }
  return total / (double(ow) * double(h - 2 * r));
}

}  // namespace pvtc::compare
