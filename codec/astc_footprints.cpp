#include "codec/astc_footprints.h"

#include <vector>

#include "util/error.h"

namespace pvtc {

std::string footprint_name(Footprint f) {
  std::string s = std::to_string(f.x) + "x" + std::to_string(f.y);
  return f.z == 1 ? s : s + "x" + std::to_string(f.z);
}

namespace {
// Every distinct ASTC footprint of the table, in table order.
std::vector<Footprint> astc_footprints() {
  std::vector<Footprint> out;
  for (const auto& info : kFormats)
    if (info.family == FormatFamily::Astc && (out.empty() || !(out.back() == info.block))) out.push_back(info.block);
  return out;
}
}  // namespace

std::optional<Footprint> parse_astc_footprint(std::string_view name) {
  for (Footprint f : astc_footprints())
    if (footprint_name(f) == name) return f;
  return std::nullopt;
}

std::string astc_footprint_names(std::string_view last_separator) {
  const std::vector<Footprint> all = astc_footprints();
  std::string out;
  for (size_t i = 0; i < all.size(); ++i) {
    if (i > 0) out += i + 1 == all.size() ? last_separator : std::string_view(", ");
    out += footprint_name(all[i]);
  }
  return out;
}

Format astc_format_or_throw(std::string_view footprint, uint32_t steps, std::string_view footprint_field,
                            std::string_view steps_field) {
  const std::optional<Footprint> f = parse_astc_footprint(footprint);
  if (!f)
    throw FieldError("{" + std::string(footprint_field) + "} must be an ASTC footprint, " + astc_footprint_names() +
                     ", not '" + std::string(footprint) + "'");
  const std::optional<Format> format = astc_format(*f, steps);
  if (!format)
    throw FieldError("{" + std::string(steps_field) +
                     "} must be 3 (steps in R, G, B) or 4 (R, G, B, A) for astc, not " + std::to_string(steps));
  return *format;
}

}  // namespace pvtc
