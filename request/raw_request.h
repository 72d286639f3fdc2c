// The layout of a headerless raw input as `pvtc encode --raw-*` gives it, in words (XxYxZ, X,Y,Z), and its
// io::RawLayout.
#pragma once

#include <cstdint>
#include <string>

#include "io/load.h"

namespace pvtc::request {

struct RawRequest {
  std::string extent, type = "uint8", spacing = "1,1,1";
  uint32_t steps = 1;
  uint64_t header_bytes = 0;
  bool big_endian = false;
};

// FieldError (fields raw_extent, raw_type, raw_spacing) for a word that is not one.
io::RawLayout raw_layout(const RawRequest& r);

}  // namespace pvtc::request
