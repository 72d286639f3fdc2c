// The reader options `pvtc import` and `pvtc encode` share (fill policy, NetCDF/HDF5 variable and
// dimensions, OpenVDB grid, DICOM frames): one definition of their names and help, and of how they reach
// io::LoadOptions. Header-only, so that the commands' own files are all that links it.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/fill.h"
#include "io/load.h"
#include "util/error.h"

namespace pvtc::cli {

struct ImportOptions {
  std::string fill = "min";
  std::string var, time_dim, dims, grid = "density";
  int component = -1;
  uint32_t frames_per_step = 0;
  uint64_t library_memory_mib = 0;
  std::string range;  // "LO:HI", empty: the range pass
};

inline void add_import_options(CLI::App& app, ImportOptions& o) {
  app.add_option("--fill", o.fill,
                 "What NaN, +-Inf and the file's own fill values become: error, min, max, zero or a number; "
                 "they are left out of the normalisation range")
      ->capture_default_str();
  app.add_option("--var", o.var, "NetCDF/HDF5: the variable (HDF5: a dataset path such as /fields/density)");
  app.add_option("--time-dim", o.time_dim,
                 "NetCDF/HDF5: the dimension that is time (default: CF time, else unlimited)");
  app.add_option("--dims", o.dims, "NetCDF/HDF5: the dimensions as T,Z,Y,X (or Z,Y,X) names, slowest first");
  app.add_option("--grid", o.grid, "OpenVDB: the grid's name")->capture_default_str();
  app.add_option("--component", o.component, "OpenVDB vector grids: component 0, 1 or 2")->check(CLI::Range(0, 2));
  app.add_option("--frames-per-step", o.frames_per_step,
                 "DICOM: frames (multi-frame file) or slices (series, in file order) per time step");
  app.add_option("--library-memory", o.library_memory_mib,
                 "NetCDF/HDF5/OpenVDB/DICOM: the MiB their library may use to parse the input, in a process of "
                 "its own (default: 256 plus 16 times the input's size, plus what its validated sizes need)")
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 24));
  app.add_option("--range", o.range,
                 "Normalise over LO:HI (values outside clamp) instead of the animation's own range, which takes a "
                 "first pass over every step; 'file': over the range the file states (NetCDF/HDF5 actual_range or "
                 "valid_range, NIfTI cal_min/cal_max) (docs/importers.md, \"Bounded memory\")");
}

// "LO:HI" with finite LO < HI; UsageError otherwise.
inline io::GivenRange parse_range(const std::string& text) {
  const size_t colon = text.find(':');
  char* end_lo = nullptr;
  char* end_hi = nullptr;
  io::GivenRange r;
  if (colon != std::string::npos) {
    const std::string lo = text.substr(0, colon), hi = text.substr(colon + 1);
    r.min = std::strtod(lo.c_str(), &end_lo);
    r.max = std::strtod(hi.c_str(), &end_hi);
    if (!lo.empty() && !hi.empty() && *end_lo == '\0' && *end_hi == '\0' && std::isfinite(r.min) &&
        std::isfinite(r.max) && r.min < r.max)
      return r;
  }
  throw UsageError("--range '" + text + "' is not LO:HI with finite numbers LO < HI");
}

// Fills the options' part of `lo`; UsageError for a bad --fill.
inline void apply_import_options(const ImportOptions& o, io::LoadOptions& lo) {
  auto fill = io::parse_fill(o.fill);
  if (!fill) throw UsageError("--fill '" + o.fill + "' is not error, min, max, zero or a finite number");
  lo.fill = *fill;
  lo.variable = o.var;
  lo.time_dim = o.time_dim;
  lo.dims = o.dims;
  lo.grid = o.grid;
  if (o.component >= 0) lo.component = o.component;
  lo.frames_per_step = o.frames_per_step;
  lo.library_memory = o.library_memory_mib << 20;
  if (o.range == "file")
    lo.range_from_file = true;
  else if (!o.range.empty())
    lo.range = parse_range(o.range);
}

// The import report's fill line, on stdout, when there were any.
inline void print_fill(const io::LoadReport& report, const io::LoadOptions& lo) {
  if (report.fill.count.total() > 0) std::printf("  %s\n", io::describe_fill(report.fill, lo.fill).c_str());
}

}  // namespace pvtc::cli
