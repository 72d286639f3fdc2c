#include "codec/block_decode.h"

#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "codec/palette.h"
#include "util/endian.h"

namespace pvtc {

namespace {
void decode_colour(const uint8_t* b, DecodeProfile p, bool dxt3, Rgba8 out[16]) {
  const auto pal = bc1_palette(load_le16(b), load_le16(b + 2), p, dxt3);
  const uint32_t codes = load_le32(b + 4);
  for (int i = 0; i < 16; ++i) out[i] = pal[(codes >> (2 * i)) & 3];
}
}  // namespace

void decode_bc1_block(const uint8_t* block8, DecodeProfile p, Rgba8 out[16]) {
  decode_colour(block8, p, false, out);
}

void decode_bc2_block(const uint8_t* block16, DecodeProfile p, Rgba8 out[16]) {
  decode_colour(block16 + 8, p, true, out);
  const uint64_t alpha = load_le64(block16);
  for (int i = 0; i < 16; ++i) out[i].a = uint8_t(17 * ((alpha >> (4 * i)) & 15));
}

std::vector<Rgba8> decode_group_texels(Format f, Extent3 extent, std::span<const uint8_t> payload,
                                       DecodeProfile p) {
  auto expected = group_bytes(f, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(f)) + " group of extent " + extent.to_string() +
                                " needs " + (expected ? std::to_string(*expected) : std::string("too many")) +
                                " bytes, got " + std::to_string(payload.size()));
  const Extent3 pe = padded_extent(f, extent);
  std::vector<Rgba8> out(pe.voxels());
  if (f == Format::Raw) {
    for (size_t i = 0; i < out.size(); ++i) out[i] = {payload[i], 0, 0, 255};
    return out;
  }
  const uint32_t bx = blocks_x(f, extent), by = blocks_y(f, extent);
  const size_t bb = format_info(f).block_bytes;
  const bool bc2 = f == Format::EPVTC;
  tbb::parallel_for(uint32_t(0), pe.z, [&](uint32_t z) {
    Rgba8 t[16];
    for (uint32_t j = 0; j < by; ++j)
      for (uint32_t i = 0; i < bx; ++i) {
        const uint8_t* b = payload.data() + ((uint64_t(z) * by + j) * bx + i) * bb;
        bc2 ? decode_bc2_block(b, p, t) : decode_bc1_block(b, p, t);
        for (uint32_t r = 0; r < 4; ++r)
          for (uint32_t c = 0; c < 4; ++c) out[pe.index(4 * i + c, 4 * j + r, z)] = t[4 * r + c];
      }
  });
  return out;
}

}  // namespace pvtc
