// trace_pixel() reproduces render_frame()'s pixels exactly, and its error attribution is zero against the
// rendered data itself.
#include "reference/trace.h"
#include "tests/support/noisy_blob.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "codec/group_codec.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

std::vector<uint8_t> blob(Extent3 e, uint32_t seed) { return test::noisy_blob(e, seed, {0.5, 0.5, 0.5, 1.8, 30}); }

// Step 1 of three steps in format f: the raw voxels, or the texels of their group decoded under `profile`.
FrameVolume volume_of(Format f, Extent3 e, std::span<const std::span<const uint8_t>> steps, DecodeProfile profile) {
  if (f == Format::Raw) return frame_volume_raw(e, steps[1]);
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  return frame_volume_group(f, e, encode_group(opt, e, steps), 1, profile);
}

}  // namespace

TEST_CASE("trace_pixel's final colour equals render_frame's pixel", "[reference][trace]") {
  const Extent3 e{13, 10, 7};
  const auto s0 = blob(e, 1), s1 = blob(e, 2), s2 = blob(e, 3);
  const std::span<const uint8_t> spans[] = {s0, s1, s2};
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (LayerInterpolation layers : {LayerInterpolation::Fixed8, LayerInterpolation::Float}) {
      const FrameVolume vol = volume_of(f, e, spans, DecodeProfile::Llvmpipe);
      SceneParams p;
      p.rotation_deg = {31, -47, 12};
      p.scale = 1.3;
      p.width = 40;
      p.height = 33;
      p.layers = layers;
      const Scene scene = make_scene(e, {1, 1.2, 1.5}, transfer_preset("vorticity"), p);
      const std::vector<uint8_t> img = render_frame(scene, vol);
      size_t traced_samples = 0, mismatches = 0;
      for (uint32_t py = 0; py < scene.height; ++py)
        for (uint32_t px = 0; px < scene.width; ++px) {
          const PixelTrace t = trace_pixel(scene, vol, px, py, s1);
          traced_samples += t.samples.size();
          for (int c = 0; c < 4; ++c) mismatches += t.final_colour[c] != img[(size_t(py) * scene.width + px) * 4 + c];
          if (!t.samples.empty()) {
            CHECK(t.samples.back().dst == t.final_colour);
            for (size_t i = 1; i < t.samples.size(); ++i) CHECK(t.samples[i - 1].slice < t.samples[i].slice);
          }
          if (f == Format::Raw) {  // the original is the rendered data: no error anywhere
            CHECK(t.original_colour == t.final_colour);
            for (const TraceSample& s : t.samples) {
              CHECK(s.original_value == s.value);
              CHECK(s.contribution == std::array<int32_t, 4>{0, 0, 0, 0});
            }
          }
        }
      INFO("format " << to_string(f) << ", layers " << to_string(layers));
      CHECK(traced_samples > 0);
      CHECK(mismatches == 0);
    }
}

TEST_CASE("trace_pixel's samples are inside the volume and their taps in the texture", "[reference][trace]") {
  const Extent3 e{9, 9, 9};
  const auto s0 = blob(e, 4);
  const FrameVolume vol = frame_volume_raw(e, s0);
  SceneParams p;
  p.width = p.height = 16;
  const Scene scene = make_scene(e, {}, transfer_preset("fire"), p);
  const PixelTrace t = trace_pixel(scene, vol, 8, 8);
  REQUIRE(!t.samples.empty());
  CHECK(!t.has_original);
  for (const TraceSample& s : t.samples) {
    CHECK(inside_volume(s.v));
    for (const Texel3& tap : s.taps) {
      CHECK((tap[0] >= 0 && tap[0] < 9 && tap[1] >= 0 && tap[1] < 9 && tap[2] >= 0 && tap[2] < 9));
    }
  }
  CHECK_THROWS_AS(trace_pixel(scene, vol, 16, 0), std::invalid_argument);
  CHECK_THROWS_AS(trace_pixel(scene, vol, 0, 8, std::vector<uint8_t>(5)), std::invalid_argument);
}

TEST_CASE("trace_pixel under softpipe's row, its defect included, equals render_frame under it",
          "[reference][trace][softpipe]") {
  const Extent3 e{40, 14, 9};  // wider than a 32-texel tile: the defect moves taps
  const auto s0 = blob(e, 5), s1 = blob(e, 6), s2 = blob(e, 7);
  const std::span<const uint8_t> spans[] = {s0, s1, s2};
  for (const DriverModel& model : {driver_model("softpipe"), driver_model("softpipe").without_defects()})
    for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
      const FrameVolume vol = volume_of(f, e, spans, model.decode);
      SceneParams p;
      p.rotation_deg = {20, 35, 10};
      p.width = 36;
      p.height = 30;
      const Scene scene = make_scene(e, {1, 1, 1}, transfer_preset("ct"), p);
      RenderOptions ro;
      ro.model = model;
      const std::vector<uint8_t> img = render_frame(scene, vol, ro);
      size_t mismatches = 0, moved = 0;
      for (uint32_t py = 0; py < scene.height; ++py)
        for (uint32_t px = 0; px < scene.width; ++px) {
          const PixelTrace t = trace_pixel(scene, vol, px, py, {}, model);
          for (int c = 0; c < 4; ++c) mismatches += t.final_colour[c] != img[(size_t(py) * scene.width + px) * 4 + c];
          for (const TraceSample& s : t.samples) moved += s.defect;
        }
      INFO(model.describe() << ", " << to_string(f));
      CHECK(mismatches == 0);
      CHECK((moved > 0) == (f == Format::Raw && !model.defects.empty()));
    }
}
