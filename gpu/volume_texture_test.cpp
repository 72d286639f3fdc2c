#include "gpu/volume_texture.h"

#include <random>

#include <catch2/catch.hpp>

#include "gpu/gl_test_context.h"
#include "util/error.h"

using namespace pvtc;

TEST_CASE("group payloads reach the texture byte for byte through the PBOs", "[gl][texture]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{10, 7, 5};
  std::mt19937 rng(3);
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    gpu::GroupTexture tex(ctx, f, e);
    CHECK(tex.target() == (f == Format::Raw ? GL_TEXTURE_3D : GL_TEXTURE_2D_ARRAY));
    CHECK(tex.padded() == padded_extent(f, e));
    for (int round = 0; round < 3; ++round) {  // both buffers, then the first again
      std::vector<uint8_t> payload(*group_bytes(f, e));
      for (auto& b : payload) b = uint8_t(rng());
      tex.upload(payload);
      CHECK(tex.read_back() == payload);
    }
    CHECK_THROWS_AS(tex.upload(std::vector<uint8_t>(3)), std::invalid_argument);
  }
}

TEST_CASE("ASTC groups: 2D footprints reach a 2D array block for block, 3D ones are refused naming the extension",
          "[gl][texture][astc][softpipe]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{23, 19, 3};  // a multiple of no footprint
  std::mt19937 rng(7);
  for (const FormatInfo& fi : kFormats) {
    if (!is_astc(fi.format)) continue;
    INFO(fi.name);
    if (fi.block.z > 1) {
      CHECK_THAT(gpu::format_unsupported(ctx.info(), fi.format),
                 Catch::Matchers::Contains("GL_OES_texture_compression_astc"));
      CHECK_THROWS_AS(gpu::GroupTexture(ctx, fi.format, e), UnsupportedError);
      continue;
    }
    CHECK(gpu::format_unsupported(ctx.info(), fi.format).empty());
    gpu::GroupTexture tex(ctx, fi.format, e);
    CHECK(tex.target() == GL_TEXTURE_2D_ARRAY);
    CHECK(tex.padded() == padded_extent(fi.format, e));
    std::vector<uint8_t> payload(*group_bytes(fi.format, e));
    for (auto& b : payload) b = uint8_t(rng());
    tex.upload(payload);
    CHECK(tex.read_back() == payload);
  }
}

TEST_CASE("VTC 3D textures: refused with the extension named where it is not exposed, else exact",
          "[gl][texture][vtc]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{10, 7, 6};  // odd x, y and a last brick layer of depth 2
  if (!gpu::vtc_supported(ctx)) {
    // Mesa implements neither VTC nor S3TC on GL_TEXTURE_3D (SPEC §6): the request must fail clearly.
    try {
      gpu::GroupTexture tex(ctx, Format::PVTC, e, Layout::VtcBricks);
      FAIL("a VTC texture was created without GL_NV_texture_compression_vtc");
    } catch (const UnsupportedError& err) {
      CHECK_THAT(err.what(), Catch::Matchers::Contains("GL_NV_texture_compression_vtc"));
    }
    return;
  }
  // A driver that exposes it: the blocks reach the 3D texture in brick order and come back unchanged.
  std::mt19937 rng(5);
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    gpu::GroupTexture tex(ctx, f, e, Layout::VtcBricks);
    CHECK(tex.target() == GL_TEXTURE_3D);
    std::vector<uint8_t> payload(*group_bytes(f, e));
    for (auto& b : payload) b = uint8_t(rng());
    tex.upload(payload);
    CHECK(tex.read_back() == payload);
  }
}
