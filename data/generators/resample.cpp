#include "data/generators/resample.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include <tbb/parallel_for.h>

#include "util/error.h"

namespace pvtc::data {

namespace {

// Input taps and weight for output index i of n along an axis of m samples.
struct Tap {
  uint32_t i0, i1;
  float w;
};

std::vector<Tap> taps(uint32_t n, uint32_t m) {
  std::vector<Tap> out(n);
  for (uint32_t i = 0; i < n; ++i) {
    double u = n > 1 ? double(i) * double(m - 1) / double(n - 1) : 0.5 * double(m - 1);
    uint32_t i0 = std::min(uint32_t(u), m - 1);
    uint32_t i1 = std::min(i0 + 1, m - 1);
    out[i] = {i0, i1, float(u - i0)};
  }
  return out;
}

void resample_slice(const std::vector<float>& src, Extent3 in, const std::vector<Tap>& tx, const std::vector<Tap>& ty,
                    const Tap& tz, float* out) {
  const uint64_t sx = in.x, sxy = uint64_t(in.x) * in.y;
  const float* p0 = src.data() + tz.i0 * sxy;
  const float* p1 = src.data() + tz.i1 * sxy;
  for (const Tap& y : ty) {
    const float* r00 = p0 + y.i0 * sx;
    const float* r01 = p0 + y.i1 * sx;
    const float* r10 = p1 + y.i0 * sx;
    const float* r11 = p1 + y.i1 * sx;
    for (const Tap& x : tx) {
      auto lerp = [](float a, float b, float w) { return a + (b - a) * w; };
      float c00 = lerp(r00[x.i0], r00[x.i1], x.w), c01 = lerp(r01[x.i0], r01[x.i1], x.w);
      float c10 = lerp(r10[x.i0], r10[x.i1], x.w), c11 = lerp(r11[x.i0], r11[x.i1], x.w);
      *out++ = lerp(lerp(c00, c01, y.w), lerp(c10, c11, y.w), tz.w);
    }
  }
}

double scaled_spacing(double s, uint32_t m, uint32_t n) { return n > 1 && m > 1 ? s * (m - 1) / (n - 1) : s; }

}  // namespace

Extent3 scaled_extent(Extent3 e, double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) throw UsageError("the scale factor must be positive");
  auto side = [&](uint32_t v) {
    double s = std::max(1.0, std::round(v * factor));
    if (s > std::numeric_limits<uint32_t>::max()) throw UsageError("the scaled size is too large");
    return uint32_t(s);
  };
  return {side(e.x), side(e.y), side(e.z)};
}

void resample_step(const FloatAnimation& in, uint32_t t, Extent3 size, float* out) {
  const auto tx = taps(size.x, in.extent.x), ty = taps(size.y, in.extent.y), tz = taps(size.z, in.extent.z);
  const uint64_t slice = uint64_t(size.x) * size.y;
  const auto& src = in.steps.at(t);
  tbb::parallel_for(uint32_t(0), size.z,
                    [&](uint32_t k) { resample_slice(src, in.extent, tx, ty, tz[k], out + k * slice); });
}

FloatAnimation resample(const FloatAnimation& in, Extent3 size, const Progress& progress) {
  in.validate();
  if (size.voxels() == 0) throw UsageError("cannot resample to the empty size " + size.to_string());
  FloatAnimation out;
  out.extent = size;
  out.source_type = in.source_type;
  out.spacing = {scaled_spacing(in.spacing.x, in.extent.x, size.x), scaled_spacing(in.spacing.y, in.extent.y, size.y),
                 scaled_spacing(in.spacing.z, in.extent.z, size.z)};
  out.steps.resize(in.steps.size());
  for (uint32_t t = 0; t < in.step_count(); ++t) {
    out.steps[t].resize(size.voxels());
    resample_step(in, t, size, out.steps[t].data());
    report(progress, "resampling", t + 1, in.step_count());
  }
  return out;
}

Animation quantize_resampled(const FloatAnimation& in, Extent3 size, const Progress& progress) {
  in.validate();
  if (size.voxels() == 0) throw UsageError("cannot resample to the empty size " + size.to_string());
  const bool same = size == in.extent;
  std::vector<float> buffer(same ? 0 : size.voxels());
  auto step_values = [&](uint32_t t) -> const float* {
    if (same) return in.steps[t].data();
    resample_step(in, t, size, buffer.data());
    return buffer.data();
  };
  const uint32_t steps = in.step_count();
  // Pass 1: the range over the whole animation, as quantize() computes it.
  double lo = INFINITY, hi = -INFINITY;
  for (uint32_t t = 0; t < steps; ++t) {
    const float* v = step_values(t);
    std::mutex m;
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, size.voxels()), [&](const tbb::blocked_range<uint64_t>& r) {
      double l = INFINITY, h = -INFINITY;
      bool finite = true;
      for (uint64_t i = r.begin(); i < r.end(); ++i) {
        finite = finite && std::isfinite(v[i]);
        l = std::min(l, double(v[i]));
        h = std::max(h, double(v[i]));
      }
      std::lock_guard lock(m);
      if (!finite) lo = NAN;
      lo = std::min(lo, l);
      hi = std::max(hi, h);
    });
    if (std::isnan(lo)) throw std::invalid_argument("the data holds a NaN or infinite value");
    report(progress, "normalising", t + 1, 2 * uint64_t(steps));
  }
  if (steps == 0) lo = hi = 0;
  Animation out;
  out.extent = size;
  out.spacing = {scaled_spacing(in.spacing.x, in.extent.x, size.x), scaled_spacing(in.spacing.y, in.extent.y, size.y),
                 scaled_spacing(in.spacing.z, in.extent.z, size.z)};
  out.range = {lo, hi, in.source_type};
  out.steps.resize(steps);
  // Pass 2: the codes.
  for (uint32_t t = 0; t < steps; ++t) {
    const float* v = step_values(t);
    auto& codes = out.steps[t];
    codes.resize(size.voxels());
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, size.voxels()), [&](const tbb::blocked_range<uint64_t>& r) {
      for (uint64_t i = r.begin(); i < r.end(); ++i) codes[i] = quantize_value(v[i], out.range);
    });
    report(progress, "normalising", steps + t + 1, 2 * uint64_t(steps));
  }
  return out;
}

}  // namespace pvtc::data
