#include "container/ktx.h"

#include <epoxy/gl.h>  // the GL enum values only, to check the export's own table against Khronos' numbers

#include <catch2/catch.hpp>

#include "container/dds.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/endian.h"

using namespace pvtc;

namespace {
uint32_t u32(const std::vector<uint8_t>& b, size_t at) { return load_le32(b.data() + at); }
}  // namespace

TEST_CASE("KTX export: the GL internal format of every ASTC footprint", "[container][ktx]") {
  const std::pair<Format, uint32_t> want[] = {
      {Format::Astc4x4Rgb, GL_COMPRESSED_RGBA_ASTC_4x4_KHR},
      {Format::Astc5x4Rgba, GL_COMPRESSED_RGBA_ASTC_5x4_KHR},
      {Format::Astc5x5Rgb, GL_COMPRESSED_RGBA_ASTC_5x5_KHR},
      {Format::Astc6x5Rgb, GL_COMPRESSED_RGBA_ASTC_6x5_KHR},
      {Format::Astc6x6Rgba, GL_COMPRESSED_RGBA_ASTC_6x6_KHR},
      {Format::Astc8x5Rgb, GL_COMPRESSED_RGBA_ASTC_8x5_KHR},
      {Format::Astc8x6Rgb, GL_COMPRESSED_RGBA_ASTC_8x6_KHR},
      {Format::Astc8x8Rgba, GL_COMPRESSED_RGBA_ASTC_8x8_KHR},
      {Format::Astc10x5Rgb, GL_COMPRESSED_RGBA_ASTC_10x5_KHR},
      {Format::Astc10x6Rgb, GL_COMPRESSED_RGBA_ASTC_10x6_KHR},
      {Format::Astc10x8Rgb, GL_COMPRESSED_RGBA_ASTC_10x8_KHR},
      {Format::Astc10x10Rgb, GL_COMPRESSED_RGBA_ASTC_10x10_KHR},
      {Format::Astc12x10Rgb, GL_COMPRESSED_RGBA_ASTC_12x10_KHR},
      {Format::Astc12x12Rgba, GL_COMPRESSED_RGBA_ASTC_12x12_KHR},
      {Format::Astc3x3x3Rgb, GL_COMPRESSED_RGBA_ASTC_3x3x3_OES},
      {Format::Astc4x3x3Rgb, GL_COMPRESSED_RGBA_ASTC_4x3x3_OES},
      {Format::Astc4x4x3Rgb, GL_COMPRESSED_RGBA_ASTC_4x4x3_OES},
      {Format::Astc4x4x4Rgba, GL_COMPRESSED_RGBA_ASTC_4x4x4_OES},
      {Format::Astc5x4x4Rgb, GL_COMPRESSED_RGBA_ASTC_5x4x4_OES},
      {Format::Astc5x5x4Rgb, GL_COMPRESSED_RGBA_ASTC_5x5x4_OES},
      {Format::Astc5x5x5Rgb, GL_COMPRESSED_RGBA_ASTC_5x5x5_OES},
      {Format::Astc6x5x5Rgb, GL_COMPRESSED_RGBA_ASTC_6x5x5_OES},
      {Format::Astc6x6x5Rgb, GL_COMPRESSED_RGBA_ASTC_6x6x5_OES},
      {Format::Astc6x6x6Rgba, GL_COMPRESSED_RGBA_ASTC_6x6x6_OES},
  };
  for (auto [f, gl] : want) {
    CAPTURE(to_string(f));
    CHECK(ktx_gl_internal_format(f) == gl);
  }
  // every ASTC row has an enum, the 3- and 4-step rows of a footprint the same one
  for (const auto& info : kFormats)
    if (is_astc(info.format))
      CHECK(ktx_gl_internal_format(info.format) == ktx_gl_internal_format(*astc_format(info.block, 3)));
  CHECK_THROWS_WITH(ktx_gl_internal_format(Format::PVTC), Catch::Contains("ASTC groups only, not pvtc"));
}

TEST_CASE("KTX export: a 2D footprint is a 2D array of Z layers, a 3D one a 3D texture", "[container][ktx]") {
  const Extent3 e{13, 7, 5};
  for (Format f : {Format::Astc5x5Rgba, Format::Astc4x4x4Rgb}) {
    CAPTURE(to_string(f));
    const bool three_d = format_info(f).block.z > 1;
    std::vector<uint8_t> payload(*group_bytes(f, e));
    for (size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i * 7);
    const auto file = ktx_file(f, e, payload);
    REQUIRE(file.size() == 64 + 4 + payload.size());
    CHECK(std::equal(kKtxIdentifier, kKtxIdentifier + 12, file.begin()));
    // the KTX 1.1 header's fields, by their offsets in the specification
    CHECK(u32(file, 12) == 0x04030201);  // endianness
    CHECK(u32(file, 16) == 0);           // glType
    CHECK(u32(file, 20) == 1);           // glTypeSize
    CHECK(u32(file, 24) == 0);           // glFormat
    CHECK(u32(file, 28) == ktx_gl_internal_format(f));
    CHECK(u32(file, 32) == GL_RGBA);  // glBaseInternalFormat
    CHECK(u32(file, 36) == 13);       // pixelWidth: the true size, the blocks cover the padded one
    CHECK(u32(file, 40) == 7);
    CHECK(u32(file, 44) == (three_d ? 5u : 0u));  // pixelDepth
    CHECK(u32(file, 48) == (three_d ? 0u : 5u));  // numberOfArrayElements
    CHECK(u32(file, 52) == 1);                    // faces
    CHECK(u32(file, 56) == 1);                    // mip levels
    CHECK(u32(file, 60) == 0);                    // key/value bytes
    CHECK(u32(file, 64) == payload.size());       // imageSize: all layers of level 0
    CHECK(std::equal(payload.begin(), payload.end(), file.begin() + 68));
    test::TempDir dir;
    write_ktx(dir.path() / "g.ktx", f, e, payload);
    CHECK(test::read_bytes(dir.path() / "g.ktx") == file);
  }
}

TEST_CASE("KTX export refuses a short payload and a non-ASTC format; DDS refuses ASTC", "[container][ktx]") {
  const Extent3 e{8, 8, 2};
  std::vector<uint8_t> payload(*group_bytes(Format::Astc4x4Rgb, e) - 16);
  CHECK_THROWS_WITH(ktx_file(Format::Astc4x4Rgb, e, payload), Catch::Contains("has 128 bytes, not 112"));
  std::vector<uint8_t> bc1(*group_bytes(Format::PVTC, e));
  CHECK_THROWS_WITH(ktx_file(Format::PVTC, e, bc1), Catch::Contains("ASTC groups only"));
  payload.resize(payload.size() + 16);
  CHECK_THROWS_WITH(dds_file(Format::Astc4x4Rgb, e, payload), Catch::Contains("exported as KTX"));
}
