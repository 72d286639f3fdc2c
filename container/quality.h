// Voxel error of a container against the original animation (SPEC §9; `pvtc quality`, the Python module's
// quality()): per step, per channel (the steps held in R, G, B differ in endpoint precision, SPEC §4),
// overall, and the flicker figures of the per-step PSNR. One loop and one JSON report for every caller.
#pragma once

#include <string>

#include "codec/group_codec.h"
#include "codec/metrics.h"
#include "codec/volume.h"
#include "container/container.h"
#include "util/progress.h"

namespace pvtc {

struct ContainerQuality {
  DecodeOptions decode;
  uint32_t steps_per_group = 1;
  AnimationStats stats;   // steps in order, and overall
  ErrorStats channel[4];  // the steps of each channel, R, G, B (and A): formats of 3 or 4 steps per group
};

// Decodes every group under `opt` and compares each real step with `original`'s. UsageError when the
// original's extent or step count differs from the file's (callers that report a size mismatch check
// first); FileError naming the file and the group when a group cannot be decoded. Progress "comparing".
// The original is read a step at a time, in order (a stream: memory is a group and a step).
ContainerQuality measure_quality(const ContainerReader& reader, const StepSource& original, const DecodeOptions& opt,
                                 const Progress& progress = {});
ContainerQuality measure_quality(const ContainerReader& reader, const Animation& original, const DecodeOptions& opt,
                                 const Progress& progress = {});

// The report as `pvtc quality --json` prints it (identical data: PSNR null); `file` and `original` are how it
// names the two.
std::string quality_json(const ContainerHeader& header, const ContainerQuality& q, const std::string& file,
                         const std::string& original);

}  // namespace pvtc
