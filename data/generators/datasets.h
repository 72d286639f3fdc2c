// The built-in synthetic data sets (SPEC §10: the thesis's vortex, turbulent jet and head are not
// available offline, so analogues with the same sizes are the defaults), in one registry table.
// Every generator is deterministic: a voxel is a pure function of its position, the time, the size and
// the seed, so the same options give the same bytes for any thread count. Generation is parallel over
// z-slices (TBB).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "codec/volume.h"
#include "util/progress.h"

namespace pvtc::data {

struct DatasetInfo {
  std::string_view name;  // as on the command line
  Extent3 default_size;
  uint32_t default_steps;  // 1 for static data sets (more steps repeat the volume)
  bool time_varying;
  std::string_view description;  // one line
};

// The registry, in the order `pvtc generate --list` shows it.
std::span<const DatasetInfo> datasets();
// nullptr for an unknown name.
const DatasetInfo* find_dataset(std::string_view name);

struct GenerateOptions {
  std::optional<Extent3> size;    // default: the data set's
  std::optional<uint32_t> steps;  // default: the data set's
  uint64_t seed = 1;
  Progress progress;  // "generating NAME", slices done of size.z × steps
};

// Generates a data set as float voxels (source type float32, spacing 1). Throws UsageError for an unknown
// name, an empty size or zero steps.
FloatAnimation generate(std::string_view name, const GenerateOptions& opt = {});

}  // namespace pvtc::data
