#include "codec/block_decode.h"

#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "codec/astc_group_decode.h"
#include "codec/fast_decode.h"
#include "codec/palette.h"
#include "codec/profile.h"
#include "util/endian.h"

namespace pvtc {

namespace {
void decode_colour(const uint8_t* b, DecodeProfile p, bool dxt3, Rgba8 out[16]) {
  const auto pal = bc1_palette(load_le16(b), load_le16(b + 2), p, dxt3);
  const uint32_t codes = load_le32(b + 4);
  for (int i = 0; i < 16; ++i) out[i] = pal[(codes >> (2 * i)) & 3];
}
}  // namespace

void decode_bc1_block(const uint8_t* block8, DecodeProfile p, Rgba8 out[16]) { decode_colour(block8, p, false, out); }

void decode_bc2_block(const uint8_t* block16, DecodeProfile p, Rgba8 out[16]) {
  decode_colour(block16 + 8, p, true, out);
  const uint64_t alpha = load_le64(block16);
  for (int i = 0; i < 16; ++i) out[i].a = uint8_t(17 * ((alpha >> (4 * i)) & 15));
}

std::vector<Rgba8> decode_group_texels(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p) {
  return decode_group_texels(f, extent, payload, p, DecodeKernel::Best);
}

std::vector<Rgba8> decode_group_texels(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p,
                                       DecodeKernel kernel) {
  auto expected = group_bytes(f, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(f)) + " group of extent " + extent.to_string() +
                                " needs " + (expected ? std::to_string(*expected) : std::string("too many")) +
                                " bytes, got " + std::to_string(payload.size()));
  const DecodeKernel k = resolve_kernel(kernel);
  if (!kernel_available(k))
    throw std::invalid_argument("decode kernel " + std::string(to_string(k)) + " is not available on this CPU");
  const Extent3 pe = padded_extent(f, extent);
  std::vector<Rgba8> out(pe.voxels());
  if (is_astc(f)) {
    static_assert(sizeof(Rgba8) == 4);
    astc::decode_image(payload, format_info(f).block, pe.x, pe.y, pe.z, profile_info(p).astc_model,
                       {reinterpret_cast<uint8_t*>(out.data()), out.size() * 4});
    return out;
  }
  if (f == Format::Raw) {
    for (size_t i = 0; i < out.size(); ++i) out[i] = {payload[i], 0, 0, 255};
    return out;
  }
  const uint64_t rows = uint64_t(blocks_y(f, extent)) * extent.z;
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows, 4), [&](const tbb::blocked_range<uint64_t>& r) {
    decode_rgba_rows(k, f, extent, payload.data(), p, out.data(), r.begin(), r.end());
  });
  return out;
}

void decode_group_channel(Format f, Extent3 extent, std::span<const uint8_t> payload, DecodeProfile p, uint32_t channel,
                          std::span<uint8_t> out, DecodeKernel kernel) {
  auto expected = group_bytes(f, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(f)) + " group of extent " + extent.to_string() +
                                " needs " + (expected ? std::to_string(*expected) : std::string("too many")) +
                                " bytes, got " + std::to_string(payload.size()));
  if (f == Format::Raw) throw std::invalid_argument("decode_group_channel: a raw group has no block texels");
  if (channel >= format_info(f).steps_per_group)
    throw std::invalid_argument("decode_group_channel: channel " + std::to_string(channel) + " of a " +
                                std::string(to_string(f)) + " group");
  const uint64_t want = padded_extent(f, extent).voxels() * (f == Format::EPVTC ? 2 : 1);
  if (out.size() != want)
    throw std::invalid_argument("decode_group_channel: " + std::to_string(out.size()) + " bytes for " +
                                std::to_string(want));
  if (is_astc(f)) return astc::decode_group_channel(f, extent, payload, profile_info(p).astc_model, channel, out);
  const DecodeKernel k = resolve_kernel(kernel);
  if (!kernel_available(k))
    throw std::invalid_argument("decode kernel " + std::string(to_string(k)) + " is not available on this CPU");
  const uint64_t rows = uint64_t(blocks_y(f, extent)) * extent.z;
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows, 4), [&](const tbb::blocked_range<uint64_t>& r) {
    decode_channel_rows(k, f, extent, payload.data(), p, channel, out.data(), r.begin(), r.end());
  });
}

}  // namespace pvtc
