#include "gpu/mesa_encoder.h"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "codec/block_decode.h"
#include "gpu/gl_test_context.h"

using namespace pvtc;

namespace {
std::vector<uint8_t> gradient(Extent3 e) {
  std::vector<uint8_t> img(size_t(e.voxels()) * 4);
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x) {
        uint8_t* p = img.data() + e.index(x, y, z) * 4;
        // Along x only, and collinear in RGB: the 4 texels of a block row lie on one palette line.
        p[0] = uint8_t(x * 24 + z * 5);
        p[1] = uint8_t(x * 24 + z * 5);
        p[2] = uint8_t(255 - x * 24);
        p[3] = 255;
      }
  return img;
}
}  // namespace

TEST_CASE("Mesa's encoder reproduces a colour exactly representable in RGB565", "[gl][mesa]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{8, 4, 2};
  std::vector<uint8_t> img;
  for (size_t i = 0; i < e.voxels(); ++i) img.insert(img.end(), {255, 0, 255, 255});  // (31, 0, 31)
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    const auto blocks = gpu::mesa_encode_blocks(ctx, f, e, img);
    REQUIRE(blocks.size() == *group_bytes(f, e));
    const uint32_t bytes = format_info(f).block_bytes;
    for (size_t b = 0; b < blocks.size() / bytes; ++b) {
      Rgba8 out[16];
      if (f == Format::PVTC)
        decode_bc1_block(blocks.data() + b * bytes, DecodeProfile::Ideal, out);
      else
        decode_bc2_block(blocks.data() + b * bytes, DecodeProfile::Ideal, out);
      for (const auto& t : out) CHECK((t == Rgba8{255, 0, 255, 255}));
    }
  }
}

TEST_CASE("Mesa's encoder pads to whole blocks and bounds the error of a gradient", "[gl][mesa]") {
  gpu::GlContext& ctx = gpu::test::gl_context();
  const Extent3 e{10, 7, 3};  // padded to 12 x 8
  const auto img = gradient(e);
  const auto blocks = gpu::mesa_encode_blocks(ctx, Format::PVTC, e, img);
  REQUIRE(blocks.size() == 3u * 3 * 2 * 8);
  const auto decoded = decode_group_texels(Format::PVTC, e, blocks, DecodeProfile::Ideal);
  const Extent3 p = padded_extent(Format::PVTC, e);
  int worst = 0;
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x) {
        const Rgba8& d = decoded[p.index(x, y, z)];
        const uint8_t* s = img.data() + e.index(x, y, z) * 4;
        worst = std::max({worst, std::abs(d.r - s[0]), std::abs(d.g - s[1]), std::abs(d.b - s[2])});
      }
  // Collinear colours 24 levels apart, at most 72 across a block: an encoder that takes the block's extremes
  // as end points errs by at most half a palette step (72/3/2 = 12) plus the RGB565 rounding of the end
  // points (4 levels for 5 bits).
  INFO("largest error " << worst);
  CHECK(worst <= 16);
  CHECK_THROWS_AS(gpu::mesa_encode_blocks(ctx, Format::PVTC, e, std::span<const uint8_t>(img).first(12)),
                  std::invalid_argument);
}
