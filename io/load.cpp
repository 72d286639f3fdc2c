// The entry points of io/load.h: choose the importer, assemble sequences, normalise to 8 bits.
#include "io/load.h"

#include <cmath>
#include <functional>
#include <string>

#include "io/format_modules.h"
#include "io/isolated_read.h"
#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

// A format library's read, isolated (io/isolated_read.h): `read` loads the library's module and parses, both
// in the child. Loaded in the parent, a module whose library starts threads when it is loaded (OpenVDB's
// log4cplus starts a thread pool) had those threads running while the parent forked: one of them in the
// allocator at that moment leaves its lock taken in the child. glibc's malloc takes its locks around fork;
// the sanitizers' allocator (GCC 12) does not, and the child hung (cli:import_formats under ASan, 1 run in 4
// with four in parallel).
Loaded isolated(const char* format, const char* library, const std::filesystem::path& path,
                const std::vector<std::filesystem::path>& files, const LoadOptions& opt, const Progress& progress,
                const std::function<Loaded(const LoadOptions&)>& read) {
  return read_isolated({format, library, path, files, opt.library_memory}, progress, [&](const Progress& p) {
    LoadOptions o = opt;
    o.progress = p;
    return read(o);
  });
}

Loaded read_vdb_files(const std::filesystem::path& path, const std::vector<std::filesystem::path>& files,
                      const LoadOptions& opt, const Progress& progress) {
  return isolated("OpenVDB", "OpenVDB", path, files, opt, progress,
                  [&](const LoadOptions& o) { return vdb_module().read(files, o); });
}

Loaded read_dicom_files(const std::filesystem::path& path, const std::vector<std::filesystem::path>& files,
                        const LoadOptions& opt, const Progress& progress) {
  return isolated("DICOM", "GDCM", path, files, opt, progress,
                  [&](const LoadOptions& o) { return dicom_module().read(files, o); });
}

// One file (not a sequence) of any kind but the container.
Loaded read_single(const std::filesystem::path& path, InputKind kind, const LoadOptions& opt,
                   const Progress& progress) {
  switch (kind) {
    case InputKind::Raw:
      return read_raw(path, *opt.raw, progress);
    // teem and libnifti parse here: guarded from outside (io/isolated_read.h says why), and the main path's
    // format, whose hand-over would cost more than its read.
    case InputKind::Nrrd:
      return nrrd_module().read(path, progress);
    case InputKind::Nifti:
      return nifti_module().read(path, progress);
    case InputKind::NetCdf: {
      return isolated("NetCDF", "netCDF-C", path, {path}, opt, progress,
                      [&](const LoadOptions& o) { return netcdf_module().read_netcdf(path, o); });
    }
    case InputKind::Hdf5: {
      return isolated("HDF5", "HDF5", path, {path}, opt, progress,
                      [&](const LoadOptions& o) { return netcdf_module().read_hdf5(path, o); });
    }
    case InputKind::Vdb:
      return read_vdb_files(path, {path}, opt, progress);
    case InputKind::Dicom:
      return read_dicom_files(path, {path}, opt, progress);
    case InputKind::Container:
    case InputKind::Sequence:
      break;
  }
  throw FileError(path,
                  "a sequence's files must each be a raw, NRRD, NIfTI, NetCDF or HDF5 volume (or all OpenVDB files, or "
                  "a DICOM series)");
}

Loaded read_sequence(const std::filesystem::path& path, const LoadOptions& opt) {
  std::vector<std::filesystem::path> files = sequence_files(path);
  check_step_count(path, files.size());
  // OpenVDB steps are sparse: they share the union of their bounding boxes, so they are read together.
  // So are a DICOM series' slices, sorted by position and temporal position rather than by name.
  if (!files.empty() && !opt.raw) {
    const InputKind first = detect_input(files[0], opt);
    if (first == InputKind::Vdb) return read_vdb_files(path, files, opt, opt.progress);
    if (first == InputKind::Dicom) return read_dicom_files(path, files, opt, opt.progress);
  }
  LoadOptions per_file = opt;
  if (per_file.raw) {
    if (per_file.raw->steps != 1 && per_file.raw->steps != files.size())
      throw UsageError(path.string() + ": a sequence of " + std::to_string(files.size()) +
                       " raw files needs one step per file, not " + std::to_string(per_file.raw->steps));
    per_file.raw->steps = 1;
  }
  Loaded out;
  std::optional<ValueRange> common_range;
  for (size_t i = 0; i < files.size(); ++i) {
    Loaded one = read_single(files[i], detect_input(files[i], per_file), per_file, {});
    if (one.data.step_count() != 1)
      throw FileError(files[i], "holds " + std::to_string(one.data.step_count()) +
                                    " steps; each file of a sequence must hold one step");
    if (i == 0) {
      out.data.extent = one.data.extent;
      out.data.spacing = one.data.spacing;
      out.data.source_type = one.data.source_type;
      common_range = one.recorded_range;
    } else {
      if (one.data.extent != out.data.extent)
        throw FileError(files[i], "is " + one.data.extent.to_string() + " voxels, but the sequence's first file " +
                                      files[0].filename().string() + " is " + out.data.extent.to_string());
      if (one.recorded_range != common_range) common_range.reset();
    }
    out.file_fill += one.file_fill;
    out.data.steps.push_back(std::move(one.data.steps[0]));
    report(opt.progress, "reading files", i + 1, files.size());
  }
  out.recorded_range = common_range;
  return out;
}

Loaded read_any(const std::filesystem::path& path, const LoadOptions& opt) {
  InputKind kind = detect_input(path, opt);
  if (kind == InputKind::Sequence) return read_sequence(path, opt);
  return read_single(path, kind, opt, opt.progress);
}

}  // namespace

void check_step_count(const std::filesystem::path& path, uint64_t steps) {
  if (steps > kMaxLoadSteps)
    throw FileError(path, "holds " + std::to_string(steps) + " time steps; at most " + std::to_string(kMaxLoadSteps) +
                              " can be loaded (split the animation, or encode it in parts)");
}

FloatAnimation load_float(const std::filesystem::path& path, const LoadOptions& opt, LoadReport* report) {
  if (detect_input(path, opt) == InputKind::Container) {
    // A container holds 8-bit codes only: return them in the original units of its recorded range.
    Animation a = read_container(path, opt.progress);
    FloatAnimation f;
    f.extent = a.extent;
    f.spacing = a.spacing;
    f.source_type = a.range.source_type;
    f.steps.resize(a.steps.size());
    for (size_t t = 0; t < a.steps.size(); ++t) {
      f.steps[t].resize(a.steps[t].size());
      for (size_t i = 0; i < a.steps[t].size(); ++i) f.steps[t][i] = float(a.range.to_original(a.steps[t][i]));
    }
    return f;
  }
  Loaded l = read_any(path, opt);
  FillResult fill = apply_fill(l.data, opt.fill, l.file_fill, path);
  if (report) report->fill = fill;
  return std::move(l.data);
}

Animation load_animation(const std::filesystem::path& path, const LoadOptions& opt, LoadReport* report) {
  if (detect_input(path, opt) == InputKind::Container) return read_container(path, opt.progress);
  Loaded l = read_any(path, opt);
  if (l.data.steps.empty()) throw FileError(path, "holds no steps");
  // 8-bit input is kept as it is (SPEC §1 normalises wider input only); a file written by
  // save_nrrd(Animation) also brings back its recorded range.
  auto are_codes = [&] {
    for (const auto& s : l.data.steps)
      for (float v : s)
        if (!(v >= 0 && v <= 255 && v == std::floor(v))) return false;
    return true;
  };
  if ((l.recorded_range || l.data.source_type == VoxelType::U8) && are_codes()) {
    Animation a;
    a.extent = l.data.extent;
    a.spacing = l.data.spacing;
    a.range = l.recorded_range.value_or(ValueRange{0, 255, VoxelType::U8});
    a.steps.resize(l.data.steps.size());
    for (size_t t = 0; t < l.data.steps.size(); ++t) {
      a.steps[t].resize(l.data.steps[t].size());
      for (size_t i = 0; i < l.data.steps[t].size(); ++i) a.steps[t][i] = uint8_t(l.data.steps[t][i]);
    }
    return a;
  }
  // Fill voxels first (they are NaN until then), then the range of the valid ones.
  const FillResult fill = apply_fill(l.data, opt.fill, l.file_fill, path);
  if (report) report->fill = fill;
  l.data.validate();
  Animation a;
  a.extent = l.data.extent;
  a.spacing = l.data.spacing;
  a.range = {fill.valid_min, fill.valid_max, l.data.source_type};
  a.steps.resize(l.data.steps.size());
  for (size_t t = 0; t < l.data.steps.size(); ++t) {
    a.steps[t].resize(l.data.steps[t].size());
    for (size_t i = 0; i < l.data.steps[t].size(); ++i) a.steps[t][i] = quantize_value(l.data.steps[t][i], a.range);
  }
  return a;
}

}  // namespace pvtc::io
