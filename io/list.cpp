// pvtc import --list: what an input holds, from its metadata only (no voxels are read).
#include <string>

#include "io/format_modules.h"
#include "io/isolated_read.h"
#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

// The format libraries' modules are loaded in the child that parses (inside list_isolated's callback), as in
// load.cpp: the parent never holds a library's threads when it forks.
std::vector<std::string> list_dicom(const std::filesystem::path& path, const std::vector<std::filesystem::path>& files,
                                    const LoadOptions& opt) {
  return list_isolated({"DICOM", "GDCM", path, files, opt.library_memory}, [&] { return dicom_module().list(files); });
}

}  // namespace

std::vector<std::string> list_input(const std::filesystem::path& path, const LoadOptions& opt) {
  switch (detect_input(path, opt)) {
    case InputKind::NetCdf: {
      return list_isolated({"NetCDF", "netCDF-C", path, {path}, opt.library_memory},
                           [&] { return netcdf_module().list_netcdf(path); });
    }
    case InputKind::Hdf5: {
      return list_isolated({"HDF5", "HDF5", path, {path}, opt.library_memory},
                           [&] { return netcdf_module().list_hdf5(path); });
    }
    case InputKind::Vdb: {
      return list_isolated({"OpenVDB", "OpenVDB", path, {path}, opt.library_memory},
                           [&] { return vdb_module().list(path); });
    }
    case InputKind::Sequence: {
      auto files = sequence_files(path);
      // A DICOM series lists its slices' headers; other files (raw ones need a layout to be detected) by name.
      bool dicom = false;
      try {
        dicom = !files.empty() && detect_input(files[0], opt) == InputKind::Dicom;
      } catch (const UsageError&) {
      } catch (const FileError&) {
      }
      if (dicom) return list_dicom(path, files, opt);
      std::vector<std::string> lines{"a numbered sequence of " + std::to_string(files.size()) +
                                     " files, one step each:"};
      for (const auto& f : files) lines.push_back(f.string());
      return lines;
    }
    case InputKind::Dicom:
      return list_dicom(path, {path}, opt);
    case InputKind::Raw:
    case InputKind::Nrrd:
    case InputKind::Nifti:
    case InputKind::Container:
      break;
  }
  throw UsageError(path.string() +
                   ": --list lists NetCDF variables, HDF5 datasets, OpenVDB grids and the files "
                   "of a sequence; this file holds a single volume or animation (import it, or "
                   "see 'pvtc info' for a container)");
}

}  // namespace pvtc::io
