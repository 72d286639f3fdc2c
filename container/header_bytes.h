// The fixed header to and from its 96 bytes (container/layout.h), and the consistency rules a header
// must satisfy, shared by the writer (which refuses to write a bad one) and the reader.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "container/container.h"
#include "container/layout.h"

namespace pvtc::container_layout {

using HeaderBytes = std::array<uint8_t, kHeaderBytes>;

// Includes the header checksum.
HeaderBytes encode_header(const ContainerHeader& h, uint64_t file_bytes);

// The lowest container format version that holds this header's values.
uint16_t required_version(const ContainerHeader& h);

// The first problem of the header's values (enums, sizes, products, layout for the format), or "".
std::string header_problem(const ContainerHeader& h);

struct DecodedHeader {
  ContainerHeader header;
  uint32_t group_count = 0;
  uint64_t file_bytes = 0;
};
// Checks magic, version, sizes, checksum and every field; the string is empty on success, else the problem
// (the header is then unusable).
std::string decode_header(std::span<const uint8_t> bytes, DecodedHeader& out);

// group_count() in 64 bits: steps near 2^32 must not wrap the round-up.
uint64_t groups_for(Format f, uint32_t steps);

// Bytes from the start of the file to the first payload, for n groups; nullopt on overflow.
std::optional<uint64_t> payload_start(uint64_t groups);

}  // namespace pvtc::container_layout
