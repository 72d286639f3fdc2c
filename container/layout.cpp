#include "container/layout.h"

#include <xxhash.h>

namespace pvtc::container_layout {

uint64_t checksum(std::span<const uint8_t> bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

}  // namespace pvtc::container_layout
