#include "gpu/probe_inputs.h"

#include <cmath>

namespace pvtc::gpu {

std::vector<float> probe_coordinates(uint32_t size, uint32_t n, std::mt19937_64& rng, float lo, float hi) {
  std::uniform_real_distribution<float> uniform(lo, hi);
  std::uniform_int_distribution<int> pick(0, 3);
  const double scale = double(size) * 256.0;
  std::uniform_int_distribution<int64_t> step(int64_t(std::floor(lo * scale)), int64_t(std::ceil(hi * scale)));
  std::vector<float> out;
  out.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    switch (pick(rng)) {
      case 0:
      case 1:
        out.push_back(uniform(rng));
        break;
      case 2:
        out.push_back(float((double(step(rng)) + 0.5) / scale));
        break;  // s · size · 256 near k + 1/2
      default: {
        const float s = float((double(step(rng)) + 0.5) / scale);
        out.push_back(std::nextafter(s, (i & 1) ? 2.0f * hi : 2.0f * lo - 1.0f));
      }
    }
  }
  return out;
}

std::vector<uint32_t> boundary_texels(uint32_t size) {
  std::vector<uint32_t> out;
  for (uint32_t b = kBoundaryStride; b < size; b += kBoundaryStride) out.push_back(b);
  return out;
}

std::vector<float> boundary_coordinates(uint32_t size, uint32_t n, std::mt19937_64& rng) {
  const std::vector<uint32_t> edges = boundary_texels(size);
  if (edges.empty()) return probe_coordinates(size, n, rng, 0.0f, 1.0f);
  std::uniform_int_distribution<size_t> pick_edge(0, edges.size() - 1);
  std::uniform_real_distribution<double> within(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 7);
  std::vector<float> out;
  out.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t b = edges[pick_edge(rng)];
    const int kind = pick(rng);
    // u at the start of [b − 1, b), just below its end, or anywhere in it; then nudged by ulps until the
    // coordinate's own fp32 rounding (fp32(s · size) − 0.5, the float rule) puts the taps at b − 1 and b.
    const double u = kind == 0 ? b - 1.0 : kind == 1 ? b - 1e-6 : b - 1.0 + within(rng);
    float s = float((u + 0.5) / double(size));
    const auto first_tap = [&](float c) { return int64_t(std::floor(double(c * float(size)) - 0.5)); };
    while (first_tap(s) < int64_t(b) - 1) s = std::nextafter(s, 2.0f);
    while (first_tap(s) > int64_t(b) - 1) s = std::nextafter(s, -1.0f);
    out.push_back(s);
  }
  return out;
}

}  // namespace pvtc::gpu
