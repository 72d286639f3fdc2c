#include "io/fill.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "util/error.h"

namespace pvtc::io {

std::optional<FillPolicy> parse_fill(std::string_view text) {
  if (text == "error") return FillPolicy{FillMode::Error};
  if (text == "min") return FillPolicy{FillMode::Min};
  if (text == "max") return FillPolicy{FillMode::Max};
  if (text == "zero") return FillPolicy{FillMode::Zero};
  std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return FillPolicy{FillMode::Value, v};
}

std::string to_string(const FillPolicy& p) {
  switch (p.mode) {
    case FillMode::Error:
      return "error";
    case FillMode::Min:
      return "min";
    case FillMode::Max:
      return "max";
    case FillMode::Zero:
      return "zero";
    case FillMode::Value:
      break;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", p.value);
  return buf;
}

std::string fill_refusal(const FillCount& c) {
  return "holds " + std::to_string(c.non_finite) + " NaN or infinite value(s) and " + std::to_string(c.file_fill) +
         " of its own fill values, which cannot be normalised; choose what they become with --fill "
         "min|max|zero|VALUE";
}

double fill_value(const FillPolicy& policy, double lo, double hi, bool none_valid) {
  switch (policy.mode) {
    case FillMode::Min:
      return none_valid ? 0 : lo;
    case FillMode::Max:
      return none_valid ? 0 : hi;
    case FillMode::Zero:
      return 0;
    case FillMode::Value:
      return policy.value;
    case FillMode::Error:
      break;
  }
  return 0;
}

FillResult settle_fill(const FillScan& s, const FillPolicy& policy, const std::filesystem::path& path) {
  FillResult r;
  r.count.file_fill = std::min(s.file_fill, s.non_finite);
  r.count.non_finite = s.non_finite - r.count.file_fill;
  const bool none_valid = s.lo > s.hi;
  if (s.non_finite == 0) {
    r.valid_min = none_valid ? 0 : s.lo, r.valid_max = none_valid ? 0 : s.hi;
    return r;
  }
  if (policy.mode == FillMode::Error) throw FileError(path, fill_refusal(r.count));
  r.fill_value = fill_value(policy, s.lo, s.hi, none_valid);
  r.valid_min = none_valid ? r.fill_value : s.lo;
  r.valid_max = none_valid ? r.fill_value : s.hi;
  return r;
}

FillResult apply_fill(FloatAnimation& a, const FillPolicy& policy, uint64_t file_fill,
                      const std::filesystem::path& path) {
  FillScan scan;
  scan.file_fill = file_fill;
  for (const auto& s : a.steps)
    for (float v : s) scan.add(v);
  const FillResult r = settle_fill(scan, policy, path);
  if (r.count.total() == 0) return r;
  const float f = float(r.fill_value);
  for (auto& s : a.steps)
    for (float& v : s)
      if (!std::isfinite(v)) v = f;
  return r;
}

std::string describe_fill(const FillResult& r, const FillPolicy& policy) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%llu fill voxels (%llu NaN/Inf, %llu file fill values) set to %s (%g)",
                (unsigned long long)r.count.total(), (unsigned long long)r.count.non_finite,
                (unsigned long long)r.count.file_fill, to_string(policy).c_str(), r.fill_value);
  return buf;
}

}  // namespace pvtc::io
