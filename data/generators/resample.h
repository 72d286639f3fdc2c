// Up- and down-scaling of any animation by trilinear resampling (the thesis's 256³ vortex and
// 208×258×258 jet were made by upscaling). Sample positions align the corner voxels: output voxel i of n
// reads input position i·(m−1)/(n−1) of m, so a linear ramp stays a linear ramp and the physical length
// (n−1)·spacing is kept (the spacing is scaled accordingly). Parallel over z-slices (TBB).
#pragma once

#include <optional>

#include "codec/volume.h"
#include "util/progress.h"

namespace pvtc::data {

// The extent for a scale factor: every side round(side × factor), at least 1. Throws UsageError for a
// factor that is not positive or a result too large for 32 bits.
Extent3 scaled_extent(Extent3 e, double factor);

// One step of `in` resampled to `size` into out (size.voxels() floats).
void resample_step(const FloatAnimation& in, uint32_t t, Extent3 size, float* out);

FloatAnimation resample(const FloatAnimation& in, Extent3 size, const Progress& progress = {});

// The same as quantize(resample(in, size)) (codec/volume.h: range over the whole resampled animation,
// round to nearest), without holding the resampled animation as floats: each step is resampled twice,
// once for the range and once for the codes. With size == in.extent it is a parallel quantize(in).
Animation quantize_resampled(const FloatAnimation& in, Extent3 size, const Progress& progress = {});

}  // namespace pvtc::data
