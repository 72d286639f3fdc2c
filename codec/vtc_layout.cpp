#include "codec/vtc_layout.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace pvtc {
namespace {

void check(Format f, Extent3 e, size_t a, size_t b, const char* who) {
  if (f == Format::Raw) throw std::invalid_argument(std::string(who) + ": raw groups have no block layout");
  const auto bytes = group_bytes(f, e);
  if (!bytes || a != *bytes || b != *bytes)
    throw std::invalid_argument(std::string(who) + ": a " + std::string(to_string(f)) + " group of " + e.to_string() +
                                " has " + (bytes ? std::to_string(*bytes) : "too many") + " bytes, given " +
                                std::to_string(a) + " and " + std::to_string(b));
}

// Calls fn(array_block, vtc_block) for every block, walking the VTC order.
template <typename Fn>
void for_each_block(Format f, Extent3 e, Fn fn) {
  const uint64_t nx = blocks_x(f, e), ny = blocks_y(f, e), layer = nx * ny;
  uint64_t v = 0;
  for (uint32_t z0 = 0; z0 < e.z; z0 += 4) {
    const uint32_t d = vtc_brick_depth(z0, e.z);
    for (uint64_t by = 0; by < ny; ++by)
      for (uint64_t bx = 0; bx < nx; ++bx)
        for (uint32_t dz = 0; dz < d; ++dz) fn((z0 + dz) * layer + by * nx + bx, v++);
  }
}

}  // namespace

uint64_t vtc_block_index(Format f, Extent3 e, uint32_t bx, uint32_t by, uint32_t z) {
  const uint64_t nx = blocks_x(f, e), ny = blocks_y(f, e);
  if (bx >= nx || by >= ny || z >= e.z) throw std::out_of_range("vtc_block_index: block outside the group");
  const uint32_t z0 = z & ~3u;
  const uint32_t d = vtc_brick_depth(z0, e.z);
  return uint64_t(z0) * nx * ny + (by * nx + bx) * d + (z - z0);
}

void block_array_to_vtc(Format f, Extent3 e, std::span<const uint8_t> block_array, std::span<uint8_t> vtc) {
  check(f, e, block_array.size(), vtc.size(), "block_array_to_vtc");
  const size_t b = format_info(f).block_bytes;
  for_each_block(f, e, [&](uint64_t a, uint64_t v) { std::memcpy(&vtc[v * b], &block_array[a * b], b); });
}

void vtc_to_block_array(Format f, Extent3 e, std::span<const uint8_t> vtc, std::span<uint8_t> block_array) {
  check(f, e, vtc.size(), block_array.size(), "vtc_to_block_array");
  const size_t b = format_info(f).block_bytes;
  for_each_block(f, e, [&](uint64_t a, uint64_t v) { std::memcpy(&block_array[a * b], &vtc[v * b], b); });
}

}  // namespace pvtc
