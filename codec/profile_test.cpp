#include "codec/profile.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <iterator>
#include <span>
#include <stdexcept>

#include "codec/palette.h"

using namespace pvtc;

// Tables indexed by int(profile) (palette.h, packed_palette.h, the encoder's single-colour tables) and
// profile_info() read row i as DecodeProfile(i); profile.h static_asserts it at compile time, and this
// checks the same at run time and that the check itself catches a table out of order.
TEST_CASE("kProfiles: row i is DecodeProfile(i)", "[codec][profile]") {
  for (size_t i = 0; i < kProfileCount; ++i) {
    INFO("row " << i << " (" << kProfiles[i].name << ")");
    CHECK(size_t(kProfiles[i].profile) == i);
  }
  CHECK(rows_in_enum_order(kProfiles));
  std::array<ProfileInfo, kProfileCount> swapped;
  std::copy(std::begin(kProfiles), std::end(kProfiles), swapped.begin());
  std::swap(swapped[1], swapped[2]);
  CHECK_FALSE(rows_in_enum_order(swapped));
  CHECK(rows_in_enum_order(std::span(swapped).first(1)));
}

TEST_CASE("profile names round-trip, and the name list comes from the table", "[codec][profile]") {
  for (const auto& info : kProfiles) {
    CHECK(parse_profile(info.name) == info.profile);
    CHECK(to_string(info.profile) == info.name);
    CHECK(&profile_info(info.profile) == &info);
  }
  CHECK_FALSE(parse_profile("auto").has_value());
  CHECK_FALSE(parse_profile("Ideal").has_value());
  CHECK(profile_names() == "ideal, llvmpipe, nvidia, amd, intel");
  CHECK(profile_names(" or ") == "ideal, llvmpipe, nvidia, amd or intel");
}

TEST_CASE("an unknown profile code is an error, never a fallback", "[codec][profile]") {
  const auto unknown = DecodeProfile(kProfileCount);
  CHECK_THROWS_AS(profile_info(unknown), std::invalid_argument);
  CHECK_THROWS_AS(channel_entries(unknown, 0, 31, 5), std::invalid_argument);
}
