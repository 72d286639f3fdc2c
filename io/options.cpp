#include "io/options.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace pvtc::io {

namespace {

// Splits text into exactly three fields at `sep`.
std::optional<std::array<std::string_view, 3>> three(std::string_view text, char sep) {
  std::array<std::string_view, 3> out;
  for (int i = 0; i < 3; ++i) {
    size_t p = i < 2 ? text.find(sep) : text.size();
    if (p == std::string_view::npos || (i == 2 && text.find(sep) != std::string_view::npos)) return std::nullopt;
    out[i] = text.substr(0, p);
    text = i < 2 ? text.substr(p + 1) : std::string_view{};
  }
  return out;
}

}  // namespace

std::optional<Extent3> parse_extent(std::string_view text) {
  auto parts = three(text, 'x');
  if (!parts) return std::nullopt;
  uint32_t v[3];
  for (int i = 0; i < 3; ++i) {
    std::string_view s = (*parts)[i];
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v[i]);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v[i] == 0) return std::nullopt;
  }
  return Extent3{v[0], v[1], v[2]};
}

std::optional<VoxelType> parse_voxel_type(std::string_view t) {
  if (t == "uint8" || t == "u8" || t == "uchar") return VoxelType::U8;
  if (t == "int16" || t == "i16" || t == "short") return VoxelType::I16;
  if (t == "uint16" || t == "u16" || t == "ushort") return VoxelType::U16;
  if (t == "float32" || t == "f32" || t == "float") return VoxelType::F32;
  if (t == "float64" || t == "f64" || t == "double") return VoxelType::F64;
  return std::nullopt;
}

std::optional<Spacing3> parse_spacing(std::string_view text) {
  auto parts = three(text, ',');
  if (!parts) return std::nullopt;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    std::string s((*parts)[i]);
    char* end = nullptr;
    v[i] = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v[i]) || !(v[i] > 0)) return std::nullopt;
  }
  return Spacing3{v[0], v[1], v[2]};
}

}  // namespace pvtc::io
