#include "codec/profile.h"

#include <stdexcept>
#include <string>

namespace pvtc {

const ProfileInfo& profile_info(DecodeProfile p) {
  if (size_t(p) >= kProfileCount) throw std::invalid_argument("unknown decode profile code " + std::to_string(int(p)));
  return kProfiles[size_t(p)];  // row i is DecodeProfile(i) (static_assert in profile.h)
}

std::optional<DecodeProfile> parse_profile(std::string_view name) {
  for (const auto& info : kProfiles)
    if (info.name == name) return info.profile;
  return std::nullopt;
}

std::string profile_names(std::string_view last_separator) {
  std::string out;
  for (size_t i = 0; i < kProfileCount; ++i) {
    if (i > 0) out += i + 1 == kProfileCount ? last_separator : std::string_view(", ");
    out += kProfiles[i].name;
  }
  return out;
}

std::optional<CccFormula> parse_ccc(std::string_view name) {
  if (name == "exact") return CccFormula::Exact;
  if (name == "thesis") return CccFormula::Thesis;
  return std::nullopt;
}

std::string_view to_string(CccFormula f) { return f == CccFormula::Exact ? "exact" : "thesis"; }

}  // namespace pvtc
