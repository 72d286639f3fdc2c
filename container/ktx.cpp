#include "container/ktx.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "util/atomic_file.h"
#include "util/endian.h"

namespace pvtc {

namespace {

struct GlAstcEnum {
  Footprint block;
  uint32_t internal_format;
};
// KHR_texture_compression_astc_ldr (2D) and OES_texture_compression_astc (3D) enum values.
constexpr GlAstcEnum kGlAstcEnums[] = {
    {{4, 4, 1}, 0x93B0},  {{5, 4, 1}, 0x93B1},   {{5, 5, 1}, 0x93B2},   {{6, 5, 1}, 0x93B3},   {{6, 6, 1}, 0x93B4},
    {{8, 5, 1}, 0x93B5},  {{8, 6, 1}, 0x93B6},   {{8, 8, 1}, 0x93B7},   {{10, 5, 1}, 0x93B8},  {{10, 6, 1}, 0x93B9},
    {{10, 8, 1}, 0x93BA}, {{10, 10, 1}, 0x93BB}, {{12, 10, 1}, 0x93BC}, {{12, 12, 1}, 0x93BD}, {{3, 3, 3}, 0x93C0},
    {{4, 3, 3}, 0x93C1},  {{4, 4, 3}, 0x93C2},   {{4, 4, 4}, 0x93C3},   {{5, 4, 4}, 0x93C4},   {{5, 5, 4}, 0x93C5},
    {{5, 5, 5}, 0x93C6},  {{6, 5, 5}, 0x93C7},   {{6, 6, 5}, 0x93C8},   {{6, 6, 6}, 0x93C9},
};
constexpr uint32_t kGlRgba = 0x1908;  // glBaseInternalFormat GL_RGBA
constexpr uint32_t kEndianness = 0x04030201;

void check_payload(Format format, Extent3 extent, std::span<const uint8_t> payload) {
  auto expected = group_bytes(format, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(format)) + " group of " + extent.to_string() + " has " +
                                (expected ? std::to_string(*expected) : std::string("too many")) + " bytes, not " +
                                std::to_string(payload.size()));
}

}  // namespace

uint32_t ktx_gl_internal_format(Format format) {
  if (is_astc(format))
    for (const auto& e : kGlAstcEnums)
      if (e.block == format_info(format).block) return e.internal_format;
  throw std::invalid_argument("KTX export holds ASTC groups only, not " + std::string(to_string(format)));
}

std::vector<uint8_t> ktx_header(Format format, Extent3 extent) {
  const uint32_t internal = ktx_gl_internal_format(format);
  const bool three_d = format_info(format).block.z > 1;
  const uint64_t image_bytes = *group_bytes(format, extent);
  if (image_bytes > UINT32_MAX) throw std::invalid_argument("a KTX level of " + extent.to_string() + " exceeds 4 GiB");
  std::vector<uint8_t> h(kKtxHeaderBytes + 4, 0);
  uint8_t* p = h.data();
  std::memcpy(p, kKtxIdentifier, sizeof kKtxIdentifier);
  const uint32_t fields[13] = {
      kEndianness,
      0,  // glType: 0 for compressed data
      1,  // glTypeSize: 1 for compressed data
      0,  // glFormat: 0 for compressed data
      internal,
      kGlRgba,
      extent.x,
      extent.y,
      three_d ? extent.z : 0,  // pixelDepth: 0 for 2D (array) textures
      three_d ? 0 : extent.z,  // numberOfArrayElements: one layer per z for 2D footprints
      1,                       // numberOfFaces
      1,                       // numberOfMipmapLevels
      0,                       // bytesOfKeyValueData
  };
  for (size_t i = 0; i < 13; ++i) store_le32(p + 12 + 4 * i, fields[i]);
  // imageSize of level 0: every layer's bytes (a non-cube array's level is one image, KTX 1.1 "imageSize").
  store_le32(p + kKtxHeaderBytes, uint32_t(image_bytes));
  return h;
}

std::vector<uint8_t> ktx_file(Format format, Extent3 extent, std::span<const uint8_t> payload) {
  check_payload(format, extent, payload);
  std::vector<uint8_t> out = ktx_header(format, extent);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;  // 16-byte blocks: the level ends 4-byte aligned, no mipPadding
}

void write_ktx(const std::filesystem::path& path, Format format, Extent3 extent, std::span<const uint8_t> payload) {
  check_payload(format, extent, payload);
  AtomicFile file(path);
  file.write(ktx_header(format, extent));
  file.write(payload);
  file.commit();
}

}  // namespace pvtc
