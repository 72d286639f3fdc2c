// The ASTC footprints of codec/format.h's table by name ("5x5", "4x4x4"), for the front ends' --footprint
// and their messages, and the step counts an ASTC group holds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "codec/format.h"

namespace pvtc {

// "WxH" for 2D footprints, "WxHxD" for 3D ones.
std::string footprint_name(Footprint f);
// The footprint of a name footprint_name() writes, if the table has an ASTC format of it; nullopt otherwise.
std::optional<Footprint> parse_astc_footprint(std::string_view name);
// The table's ASTC footprints in table order, joined by ", " and `last_separator`: "4x4, 5x4, ... or 6x6x6".
std::string astc_footprint_names(std::string_view last_separator = " or ");

// Steps one ASTC group holds: 3 (R, G, B; A = 255) or 4 (R, G, B, A).
inline constexpr uint32_t kAstcStepCounts[] = {3, 4};

// The ASTC format of a footprint name and step count, or a FieldError naming `footprint_field` or
// `steps_field` with the valid values (util/error.h).
Format astc_format_or_throw(std::string_view footprint, uint32_t steps, std::string_view footprint_field = "footprint",
                            std::string_view steps_field = "group_steps");

}  // namespace pvtc
