// ASTC colour endpoint modes (CEMs): a partition's unquantised 8-bit values → its two RGBA8 endpoints
// (Khronos Data Format Specification, ASTC "LDR Endpoint Decoding").
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace pvtc::astc {

using Rgba8 = std::array<uint8_t, 4>;

// The values a mode takes: 2, 4, 6 or 8.
constexpr uint32_t cem_value_count(uint32_t cem) { return (cem / 4 + 1) * 2; }
// Modes 2, 3, 7, 11, 14 and 15 are HDR: in the LDR profile they decode to the error colour.
constexpr bool cem_is_hdr(uint32_t cem) {
  return cem == 2 || cem == 3 || cem == 7 || cem == 11 || cem == 14 || cem == 15;
}
// The specification's name of a mode ("LDR RGB base+offset", ...).
std::string_view cem_name(uint32_t cem);

// The endpoints of LDR mode `cem` from `values` (cem_value_count(cem) of them, 0..255), blue contraction
// undone; false for an HDR mode.
bool decode_endpoints(uint32_t cem, const uint8_t* values, Rgba8& e0, Rgba8& e1);

}  // namespace pvtc::astc
