// The part of NetCDF and HDF5 input both libraries share (io/array_source.h): which variable, which
// dimension is time, the CF packing and missing-value attributes, and the checks before allocation.
#include "io/array_source.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "util/checked.h"
#include "util/error.h"
#include "util/isolated.h"

namespace pvtc::io {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

bool volume_candidate(const ArrayVar& v) {
  return v.numeric && !v.coordinate && (v.dims.size() == 3 || v.dims.size() == 4);
}

std::string candidates_text(const std::vector<const ArrayVar*>& c) {
  std::string s;
  for (const ArrayVar* v : c) s += (s.empty() ? "" : "; ") + describe(*v);
  return s;
}

// --var: an exact name (or HDF5 path), else a unique last path component.
const ArrayVar& choose_variable(const std::filesystem::path& path, const ArraySource& src, const std::string& want) {
  const auto& vars = src.variables();
  std::vector<const ArrayVar*> candidates;
  for (const auto& v : vars)
    if (volume_candidate(v)) candidates.push_back(&v);
  if (want.empty()) {
    if (candidates.size() == 1) return *candidates[0];
    if (candidates.empty())
      throw FileError(path,
                      "holds no numeric 3D or 4D variable" + (vars.empty() ? std::string() : " (it holds: " + [&] {
                        std::vector<const ArrayVar*> all;
                        for (const auto& v : vars) all.push_back(&v);
                        return candidates_text(all);
                      }() + ")"));
    throw UsageError(path.string() + ": holds " + std::to_string(candidates.size()) +
                     " variables that could be the volume; choose one with --var: " + candidates_text(candidates));
  }
  std::vector<const ArrayVar*> matches;
  for (const auto& v : vars)
    if (v.name == want) return v;
  for (const auto& v : vars) {
    const size_t slash = v.name.rfind('/');
    if (slash != std::string::npos && v.name.substr(slash + 1) == want) matches.push_back(&v);
  }
  if (matches.size() == 1) return *matches[0];
  throw UsageError(path.string() + ": " + (matches.empty() ? "has no variable '" : "has several variables '") + want +
                   "'" + (candidates.empty() ? std::string() : "; the 3D/4D ones: " + candidates_text(candidates)));
}

int dim_index(const ArrayVar& v, const std::string& name, const std::filesystem::path& path, const char* option) {
  for (size_t i = 0; i < v.dims.size(); ++i)
    if (v.dims[i].name == name) return int(i);
  throw UsageError(path.string() + ": " + option + " names '" + name + "', which is not a dimension of " + describe(v));
}

// roles[0] = time (-1: none), roles[1..3] = z, y, x: indices into v.dims.
std::array<int, 4> dimension_roles(const std::filesystem::path& path, const ArrayVar& v, const LoadOptions& opt) {
  const int rank = int(v.dims.size());
  std::array<int, 4> roles{-1, -1, -1, -1};
  if (!opt.dims.empty()) {
    auto names = split(opt.dims, ',');
    if (names.size() != 4 && names.size() != 3)
      throw UsageError("--dims '" + opt.dims + "' wants four names T,Z,Y,X (or three Z,Y,X)");
    if (int(names.size()) != rank)
      throw UsageError(path.string() + ": --dims gives " + std::to_string(names.size()) + " names for " + describe(v));
    const size_t first = names.size() == 4 ? 0 : 1;
    for (size_t i = 0; i < names.size(); ++i) roles[first + i] = dim_index(v, names[i], path, "--dims");
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (roles[i] >= 0 && roles[i] == roles[j])
          throw UsageError("--dims '" + opt.dims + "' names a dimension twice");
    return roles;
  }
  int time = -1;
  if (!opt.time_dim.empty()) {
    time = dim_index(v, opt.time_dim, path, "--time-dim");
  } else {
    for (int i = 0; i < rank && time < 0; ++i)
      if (v.dims[i].cf_time) time = i;
    if (rank == 4) {
      for (int i = 0; i < rank && time < 0; ++i)
        if (v.dims[i].unlimited) time = i;
      if (time < 0) time = 0;  // T, Z, Y, X: the CF order
    }
  }
  if (rank == 3 && time >= 0)
    throw FileError(path, describe(v) + " is two-dimensional over time ('" + v.dims[time].name +
                              "'); a volume needs three spatial dimensions (choose another with --var, or --dims)");
  roles[0] = time;
  int next = 1;
  for (int i = 0; i < rank; ++i)
    if (i != time) roles[next++] = i;
  return roles;
}

VoxelType source_type(const ArrayVar& v) {
  if (v.scale_factor || v.add_offset) return VoxelType::F32;
  if (v.type == "uint8") return VoxelType::U8;
  if (v.type == "int16") return VoxelType::I16;
  if (v.type == "uint16") return VoxelType::U16;
  if (v.type == "float64" || v.type == "int32" || v.type == "uint32" || v.type == "int64" || v.type == "uint64")
    return VoxelType::F64;
  return VoxelType::F32;
}

}  // namespace

std::string describe(const ArrayVar& v) {
  std::string s = v.name + "(";
  for (size_t i = 0; i < v.dims.size(); ++i)
    s += (i ? ", " : "") + v.dims[i].name + "=" + std::to_string(v.dims[i].size) + (v.dims[i].unlimited ? "*" : "");
  return s + ") " + v.type;
}

Loaded read_array_file(const std::filesystem::path& path, const ArraySource& src, const LoadOptions& opt) {
  const ArrayVar& v = choose_variable(path, src, opt.variable);
  if (!v.numeric) throw FileError(path, describe(v) + " is not numeric");
  if (v.dims.size() != 3 && v.dims.size() != 4)
    throw FileError(path, describe(v) + " has " + std::to_string(v.dims.size()) +
                              " dimensions; a volume animation needs 3 (z, y, x) or 4 (time, z, y, x)");
  const auto roles = dimension_roles(path, v, opt);
  for (const auto& d : v.dims)
    if (d.size == 0 || d.size > std::numeric_limits<uint32_t>::max())
      throw FileError(
          path, describe(v) + ": dimension '" + d.name + "' of " + std::to_string(d.size) + " is not a usable size");
  const uint64_t steps = roles[0] >= 0 ? v.dims[roles[0]].size : 1;
  check_step_count(path, steps);
  const Extent3 extent{uint32_t(v.dims[roles[3]].size), uint32_t(v.dims[roles[2]].size),
                       uint32_t(v.dims[roles[1]].size)};
  // Every size the file claims is held to what it can store before a byte is allocated.
  const auto stored = checked_product(extent.x, extent.y, extent.z, steps, v.element_bytes);
  const auto as_float = checked_product(extent.x, extent.y, extent.z, steps, sizeof(float));
  if (!stored || !as_float || *stored > src.max_data_bytes())
    throw FileError(path, describe(v) + " claims " + (stored ? std::to_string(*stored) : std::string("too many")) +
                              " bytes of data, more than the file's " + std::to_string(src.max_data_bytes()) +
                              " can hold (" + src.library() + ")");
  // Validated: the library's chunks, a step of doubles, and the floats with their copy (util/isolated.h).
  expect_memory(*stored + uint64_t(extent.voxels()) * sizeof(double) + 2 * *as_float);

  Loaded out;
  FloatAnimation& a = out.data;
  a.extent = extent;
  a.spacing = {1, 1, 1};
  a.source_type = source_type(v);
  const double scale = v.scale_factor.value_or(1), offset = v.add_offset.value_or(0);
  // Where each stored element goes: its index along each dimension times that role's stride (x fastest).
  std::vector<uint64_t> stride(v.dims.size(), 0);
  stride[roles[3]] = 1;
  stride[roles[2]] = extent.x;
  stride[roles[1]] = uint64_t(extent.x) * extent.y;
  std::vector<uint64_t> start(v.dims.size(), 0), count(v.dims.size());
  for (size_t i = 0; i < v.dims.size(); ++i) count[i] = v.dims[i].size;
  if (roles[0] >= 0) count[roles[0]] = 1;
  std::vector<double> buffer(extent.voxels());
  a.steps.resize(steps);
  for (uint64_t t = 0; t < steps; ++t) {
    if (roles[0] >= 0) start[roles[0]] = t;
    src.read(v, start, count, buffer.data());
    auto& s = a.steps[t];
    s.resize(extent.voxels());
    std::vector<uint64_t> idx(v.dims.size(), 0);
    uint64_t at = 0;
    for (double raw : buffer) {
      const bool missing = std::find(v.fill_values.begin(), v.fill_values.end(), raw) != v.fill_values.end() ||
                           (v.valid_min && raw < *v.valid_min) || (v.valid_max && raw > *v.valid_max);
      if (missing) {
        ++out.file_fill;
        s[at] = NAN;
      } else {
        s[at] = float(raw * scale + offset);
      }
      // The next element in C order: advance the fastest dimension, carrying into slower ones.
      for (int d = int(v.dims.size()) - 1; d >= 0; --d) {
        if (++idx[d] < count[d]) {
          at += stride[d];
          break;
        }
        at -= stride[d] * (count[d] - 1);
        idx[d] = 0;
      }
    }
    report(opt.progress, "reading", t + 1, steps);
  }
  return out;
}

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

Loaded read_netcdf(const std::filesystem::path& path, const LoadOptions& opt) {
  return read_array_file(path, *open_netcdf(path), opt);
}

Loaded read_hdf5(const std::filesystem::path& path, const LoadOptions& opt) {
  return read_array_file(path, is_netcdf4(path) ? *open_netcdf(path) : *open_hdf5(path), opt);
}

std::vector<std::string> list_netcdf(const std::filesystem::path& path) {
  auto lines = list_arrays(*open_netcdf(path));
  lines.insert(lines.begin(), is_zarr_store(path)
                                  ? "Zarr arrays, through NCZarr (name(dimension=size, ...) type):"
                                  : "NetCDF-3 variables (name(dimension=size, ...; * unlimited) type):");
  return lines;
}

std::vector<std::string> list_hdf5(const std::filesystem::path& path) {
  const bool nc4 = is_netcdf4(path);
  auto lines = list_arrays(nc4 ? *open_netcdf(path) : *open_hdf5(path));
  lines.insert(lines.begin(), nc4 ? "netCDF-4 variables (name(dimension=size, ...; * unlimited) type):"
                                  : "HDF5 datasets (path(dimension=size, ...; * unlimited) type):");
  return lines;
}

}  // namespace pvtc::io
