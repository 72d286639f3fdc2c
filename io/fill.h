// The fill policy (docs/importers.md, "Fill values"): what becomes of voxels that hold no value — NaN, ±Inf,
// and the values a file itself declares as missing (NetCDF's _FillValue, missing_value, values outside
// valid_range, ...). Readers turn the file's own fill values into NaN and count them; apply_fill() then
// counts every non-finite voxel, computes the range of the others, and replaces the fill voxels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "codec/volume.h"

namespace pvtc::io {

enum class FillMode { Error, Min, Max, Zero, Value };

// Min by default: masked regions (land in an ocean model, empty space in a simulation) become the lowest
// value, code 0, which transfer functions show as empty; the count is always reported.
struct FillPolicy {
  FillMode mode = FillMode::Min;
  double value = 0;  // FillMode::Value only
  friend bool operator==(const FillPolicy&, const FillPolicy&) = default;
};

// "error", "min", "max", "zero" or a finite number; nullopt for anything else.
std::optional<FillPolicy> parse_fill(std::string_view text);
std::string to_string(const FillPolicy& p);  // "min", ..., or the number (%g)

struct FillCount {
  uint64_t non_finite = 0;  // NaN and ±Inf in the data itself
  uint64_t file_fill = 0;   // values the file declares missing (counted by the reader)
  uint64_t total() const { return non_finite + file_fill; }
};

// What apply_fill() did: the counts, the range of the valid voxels (min = max = the fill value when
// there are none), and the value fill voxels now hold.
struct FillResult {
  FillCount count;
  double valid_min = 0, valid_max = 0;
  double fill_value = 0;
};

// What a pass over the voxels found before any policy applies: the range of the finite ones, how many were
// not finite, and how many of those the reader counted as the file's own fill values.
struct FillScan {
  double lo = INFINITY, hi = -INFINITY;
  uint64_t non_finite = 0, file_fill = 0;
  void add(float v) {
    if (!std::isfinite(v)) {
      ++non_finite;
    } else {
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  }
};

// The policy applied to a scan: the counts, the valid range and the fill value. Throws FileError naming `path`
// under FillMode::Error when there is any fill voxel (fill_refusal's message).
FillResult settle_fill(const FillScan& scan, const FillPolicy& policy, const std::filesystem::path& path);
// The fill value under `policy` for a valid range [lo, hi] (none_valid: no voxel had a value).
double fill_value(const FillPolicy& policy, double lo, double hi, bool none_valid);
// "holds N NaN or infinite value(s) and M of its own fill values, which cannot be normalised; ...".
std::string fill_refusal(const FillCount& count);

// Counts the non-finite voxels of `a` (file_fill of them were the file's own fill values, already NaN),
// throws FileError naming `path` under FillMode::Error when there is any, and otherwise replaces them by
// the policy's value.
FillResult apply_fill(FloatAnimation& a, const FillPolicy& policy, uint64_t file_fill,
                      const std::filesystem::path& path);

// "3 fill voxels (2 NaN/Inf, 1 file fill value) set to min (-1.5)": the import report's line.
std::string describe_fill(const FillResult& r, const FillPolicy& policy);

}  // namespace pvtc::io
