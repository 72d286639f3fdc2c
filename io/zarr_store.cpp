#include "io/zarr_store.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <set>

#include "io/readers.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::io {

namespace {

// Zarr v2 dtypes NCZarr reads as they are stored: single bytes, and little-endian integers and floats.
const std::set<std::string> kReadableDtypes = {"|u1", "|i1", "<u1", "<i1", "<u2", "<i2",
                                               "<u4", "<i4", "<u8", "<i8", "<f4", "<f8"};

// A .zarray's fill_value: a number, "NaN", "Infinity", "-Infinity", or null (none).
std::optional<double> fill_value(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
  }
  return std::nullopt;
}

// Why NCZarr would misread the array described by `meta`, or "".
std::string misread(const nlohmann::json& meta) {
  if (meta.value("zarr_format", 0) != 2) return "is not a Zarr version 2 array (zarr_format is not 2)";
  if (const auto& c = meta.value("compressor", nlohmann::json()); !c.is_null())
    return "is compressed (" + (c.is_object() ? c.value("id", std::string("a codec")) : std::string("a codec")) +
           "), and this netCDF-C applies no Zarr codec: write the store with compressor=None (xarray: "
           "encoding={var: {\"compressor\": None}})";
  if (const auto& f = meta.value("filters", nlohmann::json()); !f.is_null() && !f.empty())
    return "has filters, which this netCDF-C does not apply: write it with filters=None";
  const std::string dtype = meta.value("dtype", std::string("?"));
  if (!kReadableDtypes.count(dtype))
    return "has dtype " + dtype + "; NCZarr reads single-byte and little-endian integers and floats (<i2, <f4, ...)";
  if (meta.value("order", std::string("C")) != "C") return "is in Fortran order (order \"F\"); write it in C order";
  return "";
}

}  // namespace

ZarrStore open_zarr_store(const std::filesystem::path& dir) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(dir, ec);
  // The URL's fragment starts at '#': a path holding one cannot be named to NCZarr.
  if (ec || abs.string().find('#') != std::string::npos)
    throw FileError(dir, "a Zarr store whose path holds '#', which netCDF's URL form cannot carry; rename it");
  if (std::filesystem::exists(abs / ".zarray") && !std::filesystem::exists(abs / ".zgroup"))
    throw FileError(dir,
                    "a bare Zarr array; pvtc reads the arrays of a Zarr group (as xarray writes, zarr.open_group)");
  ZarrStore store;
  store.url = "file://" + abs.lexically_normal().string() + "#mode=zarr,file";
  store.bytes = directory_bytes(abs);
  for (auto it = std::filesystem::recursive_directory_iterator(abs, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().filename() != ".zarray" || !it->is_regular_file(ec)) continue;
    const std::filesystem::path array = it->path().parent_path();
    std::string name = array.lexically_relative(abs).generic_string();
    if (name.find('/') != std::string::npos) name = "/" + name;  // a sub-group's, as netcdf_reader.cpp names it
    const nlohmann::json meta = nlohmann::json::parse(read_text_file(it->path()), nullptr, false);
    if (!meta.is_object()) throw FileError(it->path(), "not a Zarr array's metadata (not a JSON object)");
    std::string why;
    std::optional<double> fill;
    try {
      why = misread(meta);
      fill = fill_value(meta.value("fill_value", nlohmann::json()));
    } catch (const nlohmann::json::exception& e) {  // a field of the wrong JSON type
      throw FileError(it->path(), std::string("not a Zarr array's metadata (") + e.what() + ")");
    }
    if (!why.empty()) throw FileError(dir, "Zarr array '" + name + "' " + why);
    if (fill) store.fill[name] = *fill;
  }
  if (ec) throw FileError(dir, "cannot read the Zarr store: " + ec.message());
  return store;
}

}  // namespace pvtc::io
