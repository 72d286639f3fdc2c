// Loading animations from the interchange formats users have: raw files, NRRD (3D/4D), NIfTI-1
// (.nii, .nii.gz; 3D/4D), numbered sequences of files (one step each), and the project's container.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "codec/volume.h"
#include "util/progress.h"

namespace pvtc::io {

// What a headerless raw file cannot say about itself.
struct RawLayout {
  Extent3 extent;
  VoxelType type = VoxelType::U8;
  bool big_endian = false;
  uint32_t steps = 1;
  Spacing3 spacing;
  uint64_t header_bytes = 0;  // bytes to skip at the start
};

// The most steps an animation loaded into memory may have. Each step is a separate volume, so a
// compressed file claiming millions of one-voxel steps (a 4 KB .nii.gz inflates 1032-fold) would cost
// seconds and hundreds of MB in per-step overhead alone; 65536 steps is 36 minutes at 30 fps. Every
// importer checks its header against it before reading voxels (the player streams and has no limit).
inline constexpr uint32_t kMaxLoadSteps = 1u << 16;

struct LoadOptions {
  std::optional<RawLayout> raw;  // required for .raw files (and accepted for any headerless file)
  Progress progress;
};

// The original data, any voxel type, as float (for the ideal renderer and for quantisation).
// Format chosen by content (NRRD magic, NIfTI header) and extension; a directory or a printf-style
// pattern ("step%03d.nrrd") is a numbered sequence. Throws FileError naming the file and the problem.
FloatAnimation load_float(const std::filesystem::path& path, const LoadOptions& opt = {});

// The same, normalised to 8 bits over the whole animation (SPEC §1). A container file is decoded
// (ideal profile) instead of normalised again.
Animation load_animation(const std::filesystem::path& path, const LoadOptions& opt = {});

// NRRD output: a 3D file for one step, 4D (time as the slowest axis) for several; spacing and the
// original range (as key/value pairs) recorded. Written atomically.
void save_nrrd(const std::filesystem::path& path, const Animation& a);
void save_nrrd(const std::filesystem::path& path, const FloatAnimation& a);

}  // namespace pvtc::io
