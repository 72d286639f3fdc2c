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

FillResult apply_fill(FloatAnimation& a, const FillPolicy& policy, uint64_t file_fill,
                      const std::filesystem::path& path) {
  FillResult r;
  double lo = INFINITY, hi = -INFINITY;
  uint64_t bad = 0;
  for (const auto& s : a.steps)
    for (float v : s) {
      if (!std::isfinite(v)) {
        ++bad;
        continue;
      }
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  r.count.file_fill = std::min(file_fill, bad);
  r.count.non_finite = bad - r.count.file_fill;
  if (bad == 0) {
    r.valid_min = lo > hi ? 0 : lo, r.valid_max = lo > hi ? 0 : hi;
    return r;
  }
  if (policy.mode == FillMode::Error)
    throw FileError(path, "holds " + std::to_string(r.count.non_finite) + " NaN or infinite value(s) and " +
                              std::to_string(r.count.file_fill) +
                              " of its own fill values, which cannot be normalised; choose what they become "
                              "with --fill min|max|zero|VALUE");
  const bool none_valid = lo > hi;
  switch (policy.mode) {
    case FillMode::Min:
      r.fill_value = none_valid ? 0 : lo;
      break;
    case FillMode::Max:
      r.fill_value = none_valid ? 0 : hi;
      break;
    case FillMode::Zero:
      r.fill_value = 0;
      break;
    case FillMode::Value:
      r.fill_value = policy.value;
      break;
    case FillMode::Error:
      break;
  }
  r.valid_min = none_valid ? r.fill_value : lo;
  r.valid_max = none_valid ? r.fill_value : hi;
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
