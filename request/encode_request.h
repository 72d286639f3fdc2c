// What `pvtc encode` and pvtc.encode() ask of the encoder, in their words, with the defaults both show: one
// definition, so the two give the same container byte for byte from the same words.
#pragma once

#include <string>

#include "codec/group_codec.h"
#include "container/container.h"

namespace pvtc::request {

struct EncodeRequest {
  std::string format = "pvtc", quality = "high", profile = "ideal", ccc = "exact", lzo = "none";
  bool even_precision = false;
  // astc only: the block footprint ("WxH" or "WxHxD", codec/astc_footprints.h) and the steps per group
  // (3: R, G, B; 4: R, G, B, A). 5x5 with 4 steps: 1.28 bits per voxel per step, below PVTC's 1.33.
  std::string footprint = "5x5";
  uint32_t group_steps = 4;
};

// The encoder's options; a FieldError naming the field (util/error.h) for a word not in its table.
EncodeOptions encode_options(const EncodeRequest& r);
// The stage-1 codec of its `lzo` effort word (none, fast or best).
Stage1 stage1(const EncodeRequest& r);

}  // namespace pvtc::request
