// Decode on demand (render_frame from a FrameGroup, EmptySpace from blocks): the same tables as from the
// decoded texels, and the same frames, byte for byte, as render_frame of the fully decoded volume — on the
// scenes of the GL comparison (gpu/render_matrix_test.cpp) under both driver models that render, and on
// volumes with much empty space where only part of the blocks is decoded.
#include "tests/support/noisy_blob.h"

#include <random>

#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "reference/empty_space.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

std::vector<uint8_t> encode(Format f, Extent3 e, const std::vector<std::vector<uint8_t>>& steps, CccFormula ccc) {
  if (f == Format::Raw) return steps[0];
  const std::vector<std::span<const uint8_t>> spans(steps.begin(), steps.end());
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  opt.ccc = ccc;
  return encode_group(opt, e, spans);
}

FrameVolume full_decode(const FrameGroup& g, DecodeProfile profile) {
  return frame_volume_group(g.format, g.extent, g.payload, g.channel, profile);
}

struct View {
  std::array<double, 3> rotation;
  double scale;
  uint32_t width, height, slices;
};

}  // namespace

TEST_CASE("decode on demand renders the GL comparison's scenes byte for byte as the full decode",
          "[reference][render]") {
  // gpu/render_matrix_test.cpp's scenes (volumes, formats, CCC, layers, views, transfer functions, channels).
  const View views[] = {
      {{0, 0, 0}, 1.0, 32, 24, 0}, {{20, 35, 10}, 1.2, 37, 29, 23}, {{-61, 117, 205}, 1.6, 26, 34, 64}};
  size_t renders = 0;
  for (const Extent3 e : {Extent3{13, 10, 7}, Extent3{9, 14, 5}}) {
    const test::BlobShape shape{0.45, 0.55, 0.5, 1.6, 50};
    const std::vector<std::vector<uint8_t>> steps = {test::noisy_blob(e, 11, shape), test::noisy_blob(e, 12, shape),
                                                     test::noisy_blob(e, 13, shape)};
    for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
      for (CccFormula ccc : {CccFormula::Exact, CccFormula::Thesis}) {
        if (f != Format::EPVTC && ccc == CccFormula::Thesis) continue;
        const std::vector<uint8_t> payload = encode(f, e, steps, ccc);
        for (const char* model : {"llvmpipe", "softpipe"})
          for (LayerInterpolation layers : {LayerInterpolation::Fixed8, LayerInterpolation::Float}) {
            if (f == Format::Raw && layers == LayerInterpolation::Float) continue;
            for (size_t vi = 0; vi < std::size(views); ++vi) {
              SceneParams p;
              p.rotation_deg = views[vi].rotation;
              p.scale = views[vi].scale;
              p.width = views[vi].width;
              p.height = views[vi].height;
              p.slices = views[vi].slices;
              p.layers = layers;
              p.ccc = ccc;
              const Scene s = make_scene(e, {1, 1.25, 1.5}, transfer_preset(vi == 1 ? "fire" : "vorticity"), p);
              RenderOptions ro;
              ro.model = *find_driver_model(model);
              const FrameGroup g{f, e, payload, f == Format::Raw ? 0 : uint32_t(vi % 3)};
              const FrameVolume full = full_decode(g, ro.model.decode);
              INFO(to_string(f) << " model " << model << " channel " << g.channel << ": " << s.to_string());
              for (bool skip : {true, false}) {
                ro.skip_empty = skip;
                CHECK(render_frame(s, g, ro) == render_frame(s, full, ro));
              }
              ++renders;
            }
          }
      }
  }
  CHECK(renders == 2 * 2 * (1 + 2 + 4) * 3);
}

TEST_CASE("decode on demand decodes part of a mostly empty volume and renders the same bytes",
          "[reference][render][empty_space]") {
  const Extent3 e{70, 61, 53};
  const test::BlobShape shape{0.3, 0.35, 0.4, 4.0, 30};  // a blob in one corner, empty bricks around it
  const std::vector<std::vector<uint8_t>> steps = {test::noisy_blob(e, 1, shape), test::noisy_blob(e, 2, shape),
                                                   test::noisy_blob(e, 3, shape)};
  const std::array<double, 3> rotations[] = {{0, 0, 0}, {20, 30, 0}, {-61, 117, 205}};
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    const std::vector<uint8_t> payload = encode(f, e, steps, CccFormula::Exact);
    for (DecodeProfile profile : {DecodeProfile::Llvmpipe, DecodeProfile::Nvidia})
      for (uint32_t channel = 0; channel < (f == Format::Raw ? 1u : 3u); ++channel) {
        const FrameGroup g{f, e, payload, channel};
        const FrameVolume full = full_decode(g, profile);
        for (const auto& rot : rotations) {
          SceneParams p;
          p.rotation_deg = rot;
          p.width = 48;
          p.height = 40;
          const Scene s = make_scene(e, {1, 1, 1}, transfer_preset("vorticity"), p);
          RenderStats stats;
          RenderOptions ro;
          ro.stats = &stats;
          ro.model.decode = profile;  // llvmpipe's row with another decoder: the blocks decode under it
          INFO(to_string(f) << " " << to_string(profile) << " channel " << channel << ": " << s.to_string());
          CHECK(render_frame(s, g, ro) == render_frame(s, full, {}));
          if (f != Format::Raw) {
            CHECK(stats.blocks == uint64_t(blocks_x(f, e)) * blocks_y(f, e) * e.z);
            CHECK(stats.blocks_decoded > 0);
            CHECK(stats.blocks_decoded < stats.blocks / 2);
          }
        }
      }
  }
}

TEST_CASE("empty-space tables from the blocks equal those from the decoded texels", "[reference][empty_space]") {
  // Random blocks of every kind (so every palette entry, black included, and every code occur), every
  // profile and channel, partial blocks at the edges, and transfer functions that are zero except on a band
  // of values, so that the ranges' ends decide.
  std::mt19937 rng(5);
  size_t some_empty = 0, some_full = 0;  // cases with empty bricks, cases with bricks that are not
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (const Extent3 e : {Extent3{37, 22, 9}, Extent3{64, 16, 8}}) {
      const uint32_t bb = format_info(f).block_bytes;
      std::vector<uint8_t> payload(*group_bytes(f, e));
      for (size_t b = 0; b < payload.size() / bb; ++b) {
        uint8_t* blk = &payload[b * bb];
        for (uint32_t i = 0; i < bb; ++i) blk[i] = uint8_t(rng());
        uint8_t* colour = f == Format::EPVTC ? blk + 8 : blk;
        if (rng() % 2) {  // narrow palettes: the same high bits in both endpoints, so bricks can be empty
          colour[1] = colour[3];
          colour[0] = uint8_t(colour[2] ^ (rng() & 0x21));
        }
      }
      for (const auto& prof : kProfiles)
        for (uint32_t channel = 0; channel < 3; ++channel)
          for (const auto& band : {std::pair{0, 40}, std::pair{100, 140}, std::pair{250, 255}}) {
            SceneParams p;
            p.width = p.height = 8;
            Scene s = make_scene(e, {1, 1, 1}, transfer_preset("vorticity"), p);
            for (uint32_t i = 0; i < kTransferTableSize; ++i)
              s.transfer[i] = int(i) >= band.first && int(i) <= band.second ? Texel{9, 9, 9, 9} : Texel{0, 0, 0, 0};
            const FrameGroup g{f, e, payload, channel};
            const EmptySpace from_blocks(s, g, prof.profile), from_texels(s, full_decode(g, prof.profile));
            INFO(to_string(f) << " " << e.to_string() << " " << prof.name << " channel " << channel << " band "
                              << band.first << ".." << band.second);
            for (uint32_t l = 0; l < kEmptyLevels; ++l)
              REQUIRE(from_blocks.empty_table(l) == from_texels.empty_table(l));
            const size_t n = from_blocks.empty_bricks(0);
            some_empty += n > 0;
            some_full += n < from_blocks.empty_table(0).size();
            REQUIRE(from_blocks.blocks_read() == from_texels.blocks_read());
            REQUIRE(from_blocks.any() == from_texels.any());
          }
    }
  CHECK(some_empty > 100);
  CHECK(some_full > 100);
}
