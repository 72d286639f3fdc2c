// Transfer functions as small JSON files of control points (presets in data/tf/, compiled in):
//
//   { "name": "fire", "description": "...",
//     "points": [ { "value": 0, "color": [0, 0, 0], "alpha": 0 }, { "value": 255, ... } ] }
//
// value: the 8-bit voxel value 0..255, increasing (equal values make a step); color: straight (not
// premultiplied) RGB in 0..1; alpha: the opacity of one voxel spacing of material, 0..1. Between points
// the function is linear; before the first and after the last it is constant.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "reference/transfer_table.h"

namespace pvtc::reference {

struct ControlPoint {
  double value = 0;
  double r = 0, g = 0, b = 0, alpha = 0;
};

struct TransferFunction {
  std::string name;
  std::string description;
  std::vector<ControlPoint> points;  // at least one, values non-decreasing
};

// Parses JSON text; `source` names it in errors (a path or "preset NAME"). Throws pvtc::FileError.
TransferFunction parse_transfer_function(std::string_view json_text, const std::filesystem::path& source);
TransferFunction load_transfer_function(const std::filesystem::path& path);

// The transfer function of a render that names none (pvtc render --tf, pvtc.render(tf=), the suites').
inline constexpr std::string_view kDefaultTransferFunction = "vorticity";
// The presets of data/tf/ by file stem, sorted.
std::vector<std::string> transfer_preset_names();
// Throws pvtc::UsageError naming the presets when `name` is not one.
TransferFunction transfer_preset(std::string_view name);
// A preset name, or else a path to a JSON file (what a --tf option takes).
TransferFunction resolve_transfer_function(const std::string& name_or_path);

// The straight-colour table for Δs₀ (one voxel spacing): entry i is the function at value i, each channel
// rounded to nearest 8-bit.
TransferTable tabulate(const TransferFunction& tf);

}  // namespace pvtc::reference
