// Zarr v2 stores (what python-zarr, xarray and dask write) read through netCDF-C's NCZarr (docs/importers.md,
// "Zarr"). NCZarr 4.9 reads a store's chunks as they are: it applies no codec it has no plugin for (none
// are installed with Debian's libnetcdf19), nor a big-endian dtype, nor Fortran order, and returns the
// stored bytes as if they were the values. So each array's .zarray is checked here first and a store
// NCZarr would misread is refused, naming the array and the reason.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace pvtc::io {

struct ZarrStore {
  std::string url;     // what nc_open takes: "file:///abs/store.zarr#mode=zarr,file" (pure Zarr, a directory)
  uint64_t bytes = 0;  // of every file in the store, for the size check and the child's memory
  // Each array's fill_value (.zarray; NCZarr keeps it out of the attributes), by the name the netCDF
  // reader gives the variable ("temp", or "/group/temp" in a sub-group); absent where it is null.
  std::map<std::string, double> fill;
};

// Checks every array of the Zarr store `dir` (is_zarr_store, io/readers.h); FileError naming the array
// for one NCZarr would misread (a compressor or filter, a big-endian or non-numeric dtype, order "F") or
// for damaged metadata.
ZarrStore open_zarr_store(const std::filesystem::path& dir);

}  // namespace pvtc::io
