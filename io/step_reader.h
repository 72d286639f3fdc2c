// Reading an animation a time step at a time (docs/importers.md, "Bounded memory"): what the file says of
// itself first, then each step on demand, so a command that streams holds a step or a group, never the
// animation. Formats whose library can only read a file whole (and those parsed in a child,
// io/isolated_read.h) are read whole behind the same interface.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "codec/volume.h"
#include "io/load.h"

namespace pvtc::io {

struct StepLayout {
  Extent3 extent;
  Spacing3 spacing;
  VoxelType source_type = VoxelType::F32;
  uint32_t steps = 0;
  // The 8-bit range a file written by save_nrrd(Animation) records (its voxels are codes of that range).
  // A sequence's is the range every file records, final once each step has been read.
  std::optional<ValueRange> recorded_range;
  // The value range the file states for its data variable (CF's valid_range or actual_range, NIfTI's
  // cal_min/cal_max, ...), where it states one: a range source that needs no range pass.
  std::optional<ValueRange> metadata_range;
  // Why a statement the file makes is not a range (actual_range 5 .. 1, say), where it is not; the
  // stream's --range file refuses it then, other reads ignore it.
  std::string metadata_problem;
};

class StepReader {
 public:
  virtual ~StepReader() = default;
  virtual const StepLayout& layout() const = 0;
  // Voxels [first, first + out.size()) of step t as float, the file's own fill values as NaN; returns how
  // many voxels held them. Any order works, but reading front to back (step by step, each in increasing
  // chunks) is what streams cheaply: a gzip stream starts again to go back. Throws FileError naming the file.
  virtual uint64_t read(uint32_t t, uint64_t first, std::span<float> out) = 0;
  uint64_t read(uint32_t t, std::span<float> out) { return read(t, 0, out); }
  // Whether the steps come from the file as they are asked for (false: the whole file was read at open).
  virtual bool streams() const = 0;
  // The files the steps are read from, so a caller can tell whether they changed between two passes.
  virtual std::vector<std::filesystem::path> files() const = 0;
};

// The reader for any input load_float() takes but the container (which io/animation_stream.h decodes
// itself): raw files, NRRD with raw or gzip data attached, and numbered sequences of those stream; the
// rest are read whole at open. Throws as load_float() does.
std::unique_ptr<StepReader> open_step_reader(const std::filesystem::path& path, const LoadOptions& opt);

// Where the voxels of a NRRD file are, when they can be read a step at a time without teem: data attached
// to the header, raw or gzip, with no byte or line skips (the NRRD module reads and checks the header).
// NIfTI's voxels are described the same way (its module reads the header through libnifti).
struct NrrdDataLayout {
  StepLayout layout;
  VoxelType stored_type = VoxelType::U8;
  bool big_endian = false;
  bool gzip = false;
  uint64_t data_offset = 0;      // where the stored (raw or gzip) data start in the file
  uint64_t inflated_offset = 0;  // gzip: inflated bytes before the voxels (a .nii.gz's header, in the stream)
};

}  // namespace pvtc::io
