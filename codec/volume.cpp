#include "codec/volume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pvtc {

std::string Extent3::to_string() const { return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z); }

std::string_view to_string(VoxelType t) { return name_in(kVoxelTypeNames, t, "unknown"); }

size_t voxel_bytes(VoxelType t) {
  switch (t) {
    case VoxelType::U8:
      return 1;
    case VoxelType::I16:
    case VoxelType::U16:
      return 2;
    case VoxelType::F32:
      return 4;
    case VoxelType::F64:
      return 8;
  }
  return 0;
}

namespace {
template <typename Steps>
void validate_steps(const Steps& steps, Extent3 extent) {
  for (size_t t = 0; t < steps.size(); ++t)
    if (steps[t].size() != extent.voxels())
      throw std::invalid_argument("step " + std::to_string(t) + " holds " + std::to_string(steps[t].size()) +
                                  " voxels, the extent " + extent.to_string() + " needs " +
                                  std::to_string(extent.voxels()));
}
}  // namespace

void Animation::validate() const { validate_steps(steps, extent); }
void FloatAnimation::validate() const { validate_steps(steps, extent); }

uint8_t quantize_value(double v, const ValueRange& range) {
  if (!(range.max > range.min)) return 0;
  double s = (v - range.min) * 255.0 / (range.max - range.min);
  return uint8_t(std::clamp(std::nearbyint(s), 0.0, 255.0));
}

Animation quantize(const FloatAnimation& in) {
  in.validate();
  Animation out;
  out.extent = in.extent;
  out.spacing = in.spacing;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : in.steps)
    for (float v : s) {
      if (!std::isfinite(v)) throw std::invalid_argument("the data holds a NaN or infinite value");
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  if (in.steps.empty() || in.extent.voxels() == 0) lo = hi = 0;
  out.range = {lo, hi, in.source_type};
  out.steps.resize(in.steps.size());
  for (size_t t = 0; t < in.steps.size(); ++t) {
    out.steps[t].resize(in.steps[t].size());
    for (size_t i = 0; i < in.steps[t].size(); ++i) out.steps[t][i] = quantize_value(in.steps[t][i], out.range);
  }
  return out;
}

}  // namespace pvtc
