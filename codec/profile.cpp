#include "codec/profile.h"

#include <stdexcept>
#include <string>

namespace pvtc {

const ProfileInfo& profile_info(DecodeProfile p) {
  if (size_t(p) >= kProfileCount) throw std::invalid_argument("unknown decode profile code " + std::to_string(int(p)));
  return kProfiles[size_t(p)];  // row i is DecodeProfile(i) (static_assert in profile.h)
}

std::optional<DecodeProfile> parse_profile(std::string_view name) { return value_in(kProfiles, name); }

DecodeProfile profile(std::string_view name, std::string_view field) { return parse_or_throw(kProfiles, name, field); }

std::string profile_names(std::string_view last_separator) { return names_of(kProfiles, last_separator); }

std::optional<CccFormula> parse_ccc(std::string_view name) { return value_in(kCccNames, name); }

std::string_view to_string(CccFormula f) { return name_in(kCccNames, f, "thesis"); }

}  // namespace pvtc
