#include "codec/profile.h"

#include <stdexcept>
#include <string>

namespace pvtc {

const ProfileInfo& profile_info(DecodeProfile p) {
  for (const auto& info : kProfiles)
    if (info.profile == p) return info;
  throw std::invalid_argument("unknown decode profile code " + std::to_string(int(p)));
}

std::optional<DecodeProfile> parse_profile(std::string_view name) {
  for (const auto& info : kProfiles)
    if (info.name == name) return info.profile;
  return std::nullopt;
}

std::optional<CccFormula> parse_ccc(std::string_view name) {
  if (name == "exact") return CccFormula::Exact;
  if (name == "thesis") return CccFormula::Thesis;
  return std::nullopt;
}

std::string_view to_string(CccFormula f) { return f == CccFormula::Exact ? "exact" : "thesis"; }

}  // namespace pvtc
