// Encoder quality levels; what each one does is documented in codec/block_encode.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace pvtc {

enum class Quality : uint8_t { Fast = 0, High = 1, Max = 2 };
std::optional<Quality> parse_quality(std::string_view name);  // "fast", "high", "max"; nullopt otherwise
std::string_view to_string(Quality q);

}  // namespace pvtc
