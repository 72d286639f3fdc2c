#include "codec/format.h"

#include <stdexcept>

#include "util/checked.h"

namespace pvtc {

const FormatInfo& format_info(Format f) {
  for (const auto& info : kFormats)
    if (info.format == f) return info;
  throw std::invalid_argument("unknown format code " + std::to_string(int(f)));
}

std::optional<Format> parse_format(std::string_view name) { return value_in(kFormats, name); }

std::string_view to_string(Format f) { return format_info(f).name; }

std::string_view to_string(Layout l) { return name_in(kLayoutNames, l, "unknown"); }

std::optional<Layout> parse_layout(std::string_view name) { return value_in(kLayoutNames, name); }

uint32_t group_count(Format f, uint32_t steps) {
  uint64_t n = format_info(f).steps_per_group;
  return uint32_t((uint64_t(steps) + n - 1) / n);  // 64-bit: no wrap for steps near 2^32
}

uint32_t group_step(Format f, uint32_t group, uint32_t channel, uint32_t steps) {
  uint64_t t = uint64_t(group) * format_info(f).steps_per_group + channel;
  return steps == 0 ? 0 : uint32_t(std::min<uint64_t>(t, steps - 1));
}

std::optional<Format> astc_format(Footprint block, uint32_t steps_per_group) {
  for (const auto& info : kFormats)
    if (info.family == FormatFamily::Astc && info.block == block && info.steps_per_group == steps_per_group)
      return info.format;
  return std::nullopt;
}

namespace {
// ceil(v / b) without the wrap of (v + b - 1) near 2^32.
uint32_t blocks_along(uint32_t v, uint32_t b) { return v / b + (v % b != 0); }
}  // namespace

Extent3 padded_extent(Format f, Extent3 e) {
  Footprint b = format_info(f).block;
  return {blocks_along(e.x, b.x) * b.x, blocks_along(e.y, b.y) * b.y, blocks_along(e.z, b.z) * b.z};
}

uint32_t blocks_x(Format f, Extent3 e) { return blocks_along(e.x, format_info(f).block.x); }
uint32_t blocks_y(Format f, Extent3 e) { return blocks_along(e.y, format_info(f).block.y); }
uint32_t blocks_z(Format f, Extent3 e) { return blocks_along(e.z, format_info(f).block.z); }

std::optional<uint64_t> group_bytes(Format f, Extent3 e) {
  const FormatInfo& info = format_info(f);
  return checked_product(uint64_t(blocks_x(f, e)), uint64_t(blocks_y(f, e)), uint64_t(blocks_z(f, e)),
                         uint64_t(info.block_bytes));
}

}  // namespace pvtc
