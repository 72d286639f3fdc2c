// The peer-encoder hook of bench/codec_bench.cpp: anything that turns the three steps of a group into a
// PVTC (BC1) or E-PVTC (BC2) payload in the block-array layout can be a column of the benchmark.
// To add one (e.g. Mesa's GL encoder through glCompressedTexImage/glGetCompressedTexImage), write a
// function of this shape and add a row to peer_encoders() in codec_bench.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc::bench {

struct PeerEncoder {
  std::string name;  // column name, e.g. "squish-cluster"
  Format format;     // PVTC or EPVTC
  // The payload of one group (group_bytes(format, extent) bytes); `threads` > 1 may run in parallel.
  std::function<std::vector<uint8_t>(Extent3 extent, std::span<const std::span<const uint8_t>> steps)> encode;
  bool parallel = false;  // whether encode() uses TBB (single-thread timings then run under global_control 1)
};

}  // namespace pvtc::bench
