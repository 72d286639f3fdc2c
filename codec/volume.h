// The data model (SPEC §1): a volume is X×Y×Z scalar voxels, x fastest, then y, then z; an animation is
// T volumes of equal size. The codecs work on 8-bit voxels; the original range is kept so values can be
// mapped back, and the original (float) data is kept where the ideal renderer needs ground truth.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "util/name_table.h"

namespace pvtc {

struct Extent3 {
  uint32_t x = 0, y = 0, z = 0;
  uint64_t voxels() const { return uint64_t(x) * y * z; }
  uint64_t index(uint32_t i, uint32_t j, uint32_t k) const { return (uint64_t(k) * y + j) * x + i; }
  friend bool operator==(const Extent3&, const Extent3&) = default;
  std::string to_string() const;  // "104x129x129"
};

// Distance between voxel centres along each axis, in arbitrary but common units.
struct Spacing3 {
  double x = 1, y = 1, z = 1;
  friend bool operator==(const Spacing3&, const Spacing3&) = default;
};

// The voxel type the data had before it was normalised to 8 bits.
enum class VoxelType : uint8_t { U8 = 0, I16 = 1, U16 = 2, F32 = 3, F64 = 4 };
inline constexpr NameEntry<VoxelType> kVoxelTypeNames[] = {{VoxelType::U8, "uint8"},
                                                           {VoxelType::I16, "int16"},
                                                           {VoxelType::U16, "uint16"},
                                                           {VoxelType::F32, "float32"},
                                                           {VoxelType::F64, "float64"}};
std::string_view to_string(VoxelType t);
size_t voxel_bytes(VoxelType t);

// 8-bit code v stands for min + (max - min) * v / 255 in the original units.
struct ValueRange {
  double min = 0, max = 255;
  VoxelType source_type = VoxelType::U8;
  double to_original(double v8) const { return min + (max - min) * v8 / 255.0; }
  friend bool operator==(const ValueRange&, const ValueRange&) = default;
};

// An animation of 8-bit volumes, the codecs' input and the decoders' output.
struct Animation {
  Extent3 extent;
  Spacing3 spacing;
  ValueRange range;
  std::vector<std::vector<uint8_t>> steps;  // each of extent.voxels() bytes

  uint32_t step_count() const { return uint32_t(steps.size()); }
  std::span<const uint8_t> step(uint32_t t) const { return steps.at(t); }
  // Throws std::invalid_argument if a step's size does not match the extent.
  void validate() const;
};

// An animation handed out a step at a time (a file streamed by io::AnimationStream): what a writer needs to
// write one without holding it.
struct StepSource {
  Extent3 extent;
  Spacing3 spacing;
  ValueRange range;
  uint32_t steps = 0;
  // Step t's 8-bit voxels; called from one thread at a time, each step once, in increasing order.
  std::function<std::vector<uint8_t>(uint32_t t)> read;
};

// The original data in floating point (any source type widens to float exactly except int/float64
// outliers), for the ideal renderer and for quantisation.
struct FloatAnimation {
  Extent3 extent;
  Spacing3 spacing;
  VoxelType source_type = VoxelType::F32;
  std::vector<std::vector<float>> steps;

  uint32_t step_count() const { return uint32_t(steps.size()); }
  void validate() const;
};

// SPEC §1: normalise linearly with the minimum and maximum over the whole animation to 0..255,
// rounding to nearest. A constant animation maps to 0. The range is recorded in the result.
Animation quantize(const FloatAnimation& in);
// The 8-bit code of one value under a recorded range (the same rounding as quantize()).
uint8_t quantize_value(double v, const ValueRange& range);

}  // namespace pvtc
