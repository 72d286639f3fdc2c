// Stage 1 of the two-stage compression (SPEC §5): liblzo2's LZO1X on each group payload, on the CPU.
// Compression is deterministic (the same bytes for the same input, on any thread), so groups may be
// compressed in parallel. Decompression uses the safe decoder only: a damaged stream is an error, never
// an out-of-bounds write. All functions are thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "container/container.h"

namespace pvtc {

// A stage-1 stream is not what it claims: the message says what the LZO decoder found.
class Stage1Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<uint8_t> stage1_compress(Stage1 codec, std::span<const uint8_t> payload);
// Exactly decoded_size bytes or a Stage1Error (a decoder error, or a stream of another length).
std::vector<uint8_t> stage1_decompress(Stage1 codec, std::span<const uint8_t> stored, uint64_t decoded_size);
// The same into `out`, resized to decoded_size (its capacity is reused); on error its contents are unspecified.
void stage1_decompress_into(Stage1 codec, std::span<const uint8_t> stored, uint64_t decoded_size,
                            std::vector<uint8_t>& out);

}  // namespace pvtc
