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

Extent3 padded_extent(Format f, Extent3 e) {
  uint32_t b = format_info(f).block_width;
  auto up = [b](uint32_t v) { return (v + b - 1) / b * b; };
  return {up(e.x), up(e.y), e.z};
}

uint32_t blocks_x(Format f, Extent3 e) { return padded_extent(f, e).x / format_info(f).block_width; }
uint32_t blocks_y(Format f, Extent3 e) { return padded_extent(f, e).y / format_info(f).block_width; }

std::optional<uint64_t> group_bytes(Format f, Extent3 e) {
  const FormatInfo& info = format_info(f);
  if (f == Format::Raw) return checked_product(e.x, e.y, e.z);
  return checked_product(uint64_t(e.x / info.block_width + (e.x % info.block_width != 0)),
                         uint64_t(e.y / info.block_width + (e.y % info.block_width != 0)), e.z, info.block_bytes);
}

}  // namespace pvtc
