// The reference renderer's own invariants (the comparison with GL is gpu/render_matrix_test.cpp): its inline
// filter steps equal fixed8_filter.cpp, and every slice-range method and empty-space skipping give the
// same bytes as drawing every slice, at any thread count.
#include "reference/renderer.h"
#include "tests/support/noisy_blob.h"

#include <random>

#include <tbb/task_arena.h>
#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "reference/fast_taps.h"
#include "reference/fixed8_filter.h"
#include "reference/transfer_function.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

std::vector<uint8_t> blob(Extent3 e, uint32_t seed) { return test::noisy_blob(e, seed, {0.5, 0.5, 0.5, 1.8, 30}); }

FrameVolume make_volume(Format f, Extent3 e, CccFormula ccc, uint32_t channel) {
  const auto s0 = blob(e, 1), s1 = blob(e, 2), s2 = blob(e, 3);
  if (f == Format::Raw) return frame_volume_raw(e, s0);
  const std::span<const uint8_t> spans[] = {s0, s1, s2};
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  opt.ccc = ccc;
  return frame_volume_group(f, e, encode_group(opt, e, spans), channel, DecodeProfile::Llvmpipe);
}

size_t visible(const std::vector<uint8_t>& img) {
  size_t n = 0;
  for (size_t i = 3; i < img.size(); i += 4) n += img[i] != 0;
  return n;
}

}  // namespace

TEST_CASE("inline taps, lerp and transfer lookup equal the fixed-point model", "[reference][renderer]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-0.2f, 1.2f);
  for (uint32_t size : {1u, 4u, 7u, 12u, 13u, 256u, 509u}) {
    const float scale = float(size) * 256.0f;
    for (int i = 0; i < 20000; ++i) {
      float s = coord(rng);
      if (i % 4 == 1) s = (float(int(rng() % (2 * size * 256))) / 2 + 0.25f) / float(size * 256);  // near halves
      if (i % 4 == 2) s = (float(rng() % (size * 256)) + 0.5f) / scale;                            // exact halves
      const AxisTaps ref = linear_taps(s, size, Wrap::ClampToEdge);
      const Taps t = clamp_taps(s, scale, int32_t(size));
      REQUIRE(t.i0 == ref.i0);
      REQUIRE(t.i1 == ref.i1);
      REQUIRE(t.w == ref.w);
    }
  }
  for (uint32_t w = 0; w < 256; ++w)
    for (int a = 0; a < 256; a += 5)
      for (int b = 0; b < 256; b += 3)
        REQUIRE(lerp8(w, uint8_t(a), uint8_t(b)) == lerp_fixed(w, uint8_t(a), uint8_t(b)));
  const TransferTable table = make_scene({8, 8, 8}, {}, transfer_preset("fire"), {}).transfer;
  for (int i = 0; i < 50000; ++i) {
    const float s = i < 256 ? float(i) * (1.0f / 255.0f) : coord(rng);
    REQUIRE(transfer_lookup_fast(table.data(), s) == transfer_lookup(table, s));
  }
}

TEST_CASE("slice-range methods and empty-space skipping give identical images", "[reference][renderer]") {
  const Extent3 e{13, 10, 7};
  struct View {
    std::array<double, 3> rot;
    double scale;
    uint32_t w, h, slices;
  };
  const View views[] = {{{0, 0, 0}, 1.0, 24, 20, 0},
                        {{90, 0, 0}, 1.3, 17, 23, 9},
                        {{20, 35, 10}, 1.0, 31, 27, 40},
                        {{-33, 71, 152}, 0.8, 20, 20, 1},
                        {{45, 45, 0}, 2.0, 29, 18, 5}};
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (LayerInterpolation layers : {LayerInterpolation::Fixed8, LayerInterpolation::Float}) {
      const FrameVolume vol = make_volume(f, e, CccFormula::Thesis, 1);
      for (const View& view : views) {
        SceneParams p;
        p.rotation_deg = view.rot;
        p.scale = view.scale;
        p.width = view.w;
        p.height = view.h;
        p.slices = view.slices;
        p.layers = layers;
        p.ccc = CccFormula::Thesis;
        const Scene s = make_scene(e, {1, 1.2, 1.5}, transfer_preset("vorticity"), p);
        INFO(to_string(f) << " " << s.to_string());
        const auto all = render_frame(s, vol, {SliceRangeMethod::All, false});
        if (view.slices != 1) CHECK(visible(all) > 0);
        CHECK(render_frame(s, vol, {SliceRangeMethod::Analytic, false}) == all);
        CHECK(render_frame(s, vol, {SliceRangeMethod::Embree, false}) == all);
        CHECK(render_frame(s, vol, {SliceRangeMethod::Analytic, true}) == all);
        CHECK(render_frame(s, vol, {SliceRangeMethod::Embree, true}) == all);
      }
    }
}

TEST_CASE("the reference image does not depend on the thread count", "[reference][renderer]") {
  const Extent3 e{20, 16, 12};
  const FrameVolume vol = make_volume(Format::EPVTC, e, CccFormula::Exact, 2);
  SceneParams p;
  p.rotation_deg = {10, 20, 30};
  p.width = 70;
  p.height = 50;
  const Scene s = make_scene(e, {}, transfer_preset("fire"), p);
  const auto many = render_frame(s, vol);
  std::vector<uint8_t> one;
  tbb::task_arena(1).execute([&] { one = render_frame(s, vol); });
  CHECK(visible(many) > 100);
  CHECK(one == many);
}

TEST_CASE("render_frame rejects a volume of another size and float framebuffers", "[reference][renderer]") {
  const FrameVolume vol = make_volume(Format::Raw, {8, 8, 8}, CccFormula::Exact, 0);
  Scene s = make_scene({8, 8, 9}, {}, transfer_preset("fire"), {});
  CHECK_THROWS_AS(render_frame(s, vol), std::invalid_argument);
  s = make_scene({8, 8, 8}, {}, transfer_preset("fire"), {});
  s.framebuffer = FramebufferFormat::RGBA16F;
  CHECK_THROWS_AS(render_frame(s, vol), UnsupportedError);
}

TEST_CASE("brick skipping is exact for rays nearly parallel to the axes and brick faces", "[reference][renderer]") {
  const Extent3 e{41, 36, 33};  // several 8³ bricks, many empty under the transfer function
  const FrameVolume vol = make_volume(Format::EPVTC, e, CccFormula::Exact, 0);
  const std::array<double, 3> rotations[] = {{0, 1e-3, 0}, {90, 0, 1e-4}, {0, 90, 0}, {45, 0, 0}, {31, 17, 0}};
  for (const auto& rot : rotations) {
    SceneParams p;
    p.rotation_deg = rot;
    p.width = 48;
    p.height = 40;
    p.slices = 150;
    const Scene s = make_scene(e, {1, 1, 1}, transfer_preset("vorticity"), p);
    INFO(s.to_string());
    const auto all = render_frame(s, vol, {SliceRangeMethod::All, false});
    CHECK(visible(all) > 0);
    CHECK(render_frame(s, vol, {SliceRangeMethod::Analytic, true}) == all);
  }
}

namespace {

bool same_stats(const RenderStats& a, const RenderStats& b) {
  return a.samples_tested == b.samples_tested && a.samples_filtered == b.samples_filtered && a.jumps == b.jumps &&
         a.blocks_decoded == b.blocks_decoded && a.blocks == b.blocks;
}

// The packet loops this CPU runs.
std::vector<PixelLoop> packet_loops() {
  std::vector<PixelLoop> loops;
  for (PixelLoop l : {PixelLoop::Sse2, PixelLoop::Avx2})
    if (pixel_loop_available(l)) loops.push_back(l);
  return loops;
}

}  // namespace

// The packet loop (packet_loop.h) against the scalar loop, its model: the same bytes and the same samples
// tested, filtered and jumped over, pixel for pixel. Viewports 1, 3, 5 and 17 pixels wide leave packets
// partly outside the image; 16 and 33 put tile edges inside and at the end of packets; the zoomed-out views
// cross the volume's silhouette inside packets, so some lanes have no slices or start later.
TEST_CASE("the packet loops draw the scalar loop's bytes and samples", "[reference][renderer][packet]") {
  const std::vector<PixelLoop> loops = packet_loops();
#if defined(__SSE2__)
  REQUIRE(!loops.empty());
#endif
  const Extent3 e{13, 10, 7};
  struct View {
    std::array<double, 3> rot;
    double scale;
    uint32_t w, h;
  };
  const View views[] = {{{20, 35, 10}, 1.0, 1, 9},  {{0, 0, 0}, 1.0, 3, 7},     {{-33, 71, 152}, 0.8, 5, 5},
                        {{90, 0, 0}, 1.3, 17, 23},  {{45, 45, 0}, 2.0, 16, 16}, {{31, 17, 0}, 0.5, 33, 18},
                        {{0, 1e-3, 0}, 0.7, 24, 17}};
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (CccFormula ccc : {CccFormula::Exact, CccFormula::Thesis}) {
      if (f != Format::EPVTC && ccc == CccFormula::Thesis) continue;
      const FrameVolume vol = make_volume(f, e, ccc, f == Format::Raw ? 0 : 2);
      for (const View& view : views)
        for (bool skip : {false, true}) {
          SceneParams p;
          p.rotation_deg = view.rot;
          p.scale = view.scale;
          p.width = view.w;
          p.height = view.h;
          p.ccc = ccc;
          const Scene s = make_scene(e, {1, 1.2, 1.5}, transfer_preset("vorticity"), p);
          INFO(to_string(f) << " " << s.to_string() << " skip " << skip);
          RenderStats scalar_stats;
          RenderOptions scalar{SliceRangeMethod::Analytic, skip, &scalar_stats};
          scalar.loop = PixelLoop::Scalar;
          const auto want = render_frame(s, vol, scalar);
          for (PixelLoop loop : loops) {
            INFO(to_string(loop));
            RenderStats stats;
            RenderOptions o{SliceRangeMethod::Analytic, skip, &stats};
            o.loop = loop;
            CHECK(render_frame(s, vol, o) == want);
            CHECK(same_stats(stats, scalar_stats));
          }
        }
    }
}

TEST_CASE("the packet loops decode on demand and fall back where they do not draw", "[reference][renderer][packet]") {
  const Extent3 e{41, 36, 33};
  SceneParams p;
  p.rotation_deg = {31, 17, 0};
  p.width = 45;
  p.height = 29;
  p.slices = 120;
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    const auto s0 = blob(e, 4), s1 = blob(e, 5), s2 = blob(e, 6);
    std::vector<uint8_t> payload = s0;
    if (f != Format::Raw) {
      const std::span<const uint8_t> spans[] = {s0, s1, s2};
      EncodeOptions eo;
      eo.format = f;
      eo.quality = Quality::Fast;
      eo.profile = DecodeProfile::Llvmpipe;
      payload = encode_group(eo, e, spans);
    }
    const FrameGroup group{f, e, payload, f == Format::Raw ? 0u : 1u};
    for (LayerInterpolation layers : {LayerInterpolation::Fixed8, LayerInterpolation::Float}) {
      p.layers = layers;
      const Scene s = make_scene(e, {}, transfer_preset("vorticity"), p);
      INFO(to_string(f) << " " << s.to_string());
      RenderStats scalar_stats;
      RenderOptions scalar{SliceRangeMethod::Analytic, true, &scalar_stats};
      scalar.loop = PixelLoop::Scalar;
      const auto want = render_frame(s, group, scalar);
      CHECK(visible(want) > 50);
      for (PixelLoop loop : packet_loops()) {
        RenderStats stats;
        RenderOptions o{SliceRangeMethod::Analytic, true, &stats};
        o.loop = loop;
        CHECK(render_frame(s, group, o) == want);
        CHECK(same_stats(stats, scalar_stats));
      }
    }
  }
  // Texels too few for a word: the scalar loop draws them whatever is asked.
  const FrameVolume tiny = make_volume(Format::Raw, {1, 3, 1}, CccFormula::Exact, 0);
  const Scene s = make_scene({1, 3, 1}, {}, transfer_preset("vorticity"), {});
  RenderOptions o;
  o.loop = PixelLoop::Scalar;
  const auto want = render_frame(s, tiny, o);
  for (PixelLoop loop : packet_loops()) {
    o.loop = loop;
    CHECK(render_frame(s, tiny, o) == want);
  }
}

TEST_CASE("a pixel loop the CPU does not run is refused", "[reference][renderer][packet]") {
  CHECK(resolve_pixel_loop(PixelLoop::Best) != PixelLoop::Best);
  CHECK(pixel_loop_available(resolve_pixel_loop(PixelLoop::Best)));
  const FrameVolume vol = make_volume(Format::Raw, {8, 8, 8}, CccFormula::Exact, 0);
  const Scene s = make_scene({8, 8, 8}, {}, transfer_preset("fire"), {});
  for (PixelLoop loop : {PixelLoop::Sse2, PixelLoop::Avx2}) {
    RenderOptions o;
    o.loop = loop;
    if (pixel_loop_available(loop))
      CHECK_NOTHROW(render_frame(s, vol, o));
    else
      CHECK_THROWS_AS(render_frame(s, vol, o), UnsupportedError);
  }
}
