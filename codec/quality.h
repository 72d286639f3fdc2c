// Encoder quality levels; what each one does is documented in codec/block_encode.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "util/name_table.h"

namespace pvtc {

enum class Quality : uint8_t { Fast = 0, High = 1, Max = 2 };
inline constexpr NameEntry<Quality> kQualityNames[] = {
    {Quality::Fast, "fast"}, {Quality::High, "high"}, {Quality::Max, "max"}};
std::optional<Quality> parse_quality(std::string_view name);  // nullopt for a name not in kQualityNames
std::string_view to_string(Quality q);

}  // namespace pvtc
