// pvtc import --list: what an input holds, from its metadata only (no voxels are read).
#include <string>

#include "io/array_source.h"
#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

std::vector<std::string> list_arrays(const ArraySource& src) {
  std::vector<std::string> out;
  for (const auto& v : src.variables()) {
    std::string line = describe(v);
    if (v.coordinate)
      line += "  (coordinate)";
    else if (!v.numeric)
      line += "  (not numeric)";
    else if (v.dims.size() == 3 || v.dims.size() == 4)
      line += "  (a volume)";
    if (v.scale_factor || v.add_offset) line += "  packed";
    if (!v.fill_values.empty() || v.valid_min || v.valid_max) line += "  fill values";
    out.push_back(line);
  }
  if (out.empty()) out.push_back("(no variables)");
  return out;
}

}  // namespace

std::vector<std::string> list_input(const std::filesystem::path& path, const LoadOptions& opt) {
  switch (detect_input(path, opt)) {
    case InputKind::NetCdf: {
      auto lines = list_arrays(*open_netcdf(path));
      lines.insert(lines.begin(), "NetCDF-3 variables (name(dimension=size, ...; * unlimited) type):");
      return lines;
    }
    case InputKind::Hdf5: {
      const bool nc4 = is_netcdf4(path);
      auto lines = list_arrays(nc4 ? *open_netcdf(path) : *open_hdf5(path));
      lines.insert(lines.begin(), nc4 ? "netCDF-4 variables (name(dimension=size, ...; * unlimited) type):"
                                      : "HDF5 datasets (path(dimension=size, ...; * unlimited) type):");
      return lines;
    }
    case InputKind::Vdb:
      return list_vdb(path);
    case InputKind::Sequence: {
      auto files = sequence_files(path);
      // A DICOM series lists its slices' headers; other files (raw ones need a layout to be detected) by name.
      bool dicom = false;
      try {
        dicom = !files.empty() && detect_input(files[0], opt) == InputKind::Dicom;
      } catch (const UsageError&) {
      } catch (const FileError&) {
      }
      if (dicom) return list_dicom_series(files);
      std::vector<std::string> lines{"a numbered sequence of " + std::to_string(files.size()) +
                                     " files, one step each:"};
      for (const auto& f : files) lines.push_back(f.string());
      return lines;
    }
    case InputKind::Dicom:
      return list_dicom_series({path});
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
