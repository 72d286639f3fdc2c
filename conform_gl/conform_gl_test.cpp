// The conformance runner on llvmpipe, and on softpipe in the second run (label gl, conformance; PVTC_TEST_DRIVER
// as in gpu/gl_test_context.h): the probes identify the driver's model and the reference follows it, so frame
// cases are bit-exact; told to decode with the other software driver's profile instead, the compressed cases
// must fail at "decode" while the raw case (no decode stage) stays bit-exact. This is what shows the suite
// can fail.
#include <cstdlib>
#include <string_view>

#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "conform/attribution.h"
#include "conform/diagnosis.h"
#include "conform/expectations.h"
#include "conform/report.h"
#include "conform/runner.h"
#include "conform/suite.h"
#include "conform_gl/gl_backend.h"
#include "data/generators/datasets.h"
#include "gpu/context.h"
#include "reference/renderer.h"
#include "reference/slice_geometry.h"
#include "reference/transfer_function.h"

namespace pvtc::conform {
namespace {

const char* kSuite = R"({
  "name": "gl-test",
  "defaults": {"size": [24, 20, 8], "steps": 3, "image": [48, 40], "render_steps": [1], "rotate": [25, 40, 5], "tf": "fire"},
  "cases": [
    {"name": "probe-s3tc", "type": "probe", "probe": "s3tc", "samples": 256},
    {"name": "frame-raw", "format": "raw"},
    {"name": "frame-pvtc", "format": "pvtc"},
    {"name": "frame-epvtc", "format": "epvtc", "render_steps": [0, 2]},
    {"name": "frame-pvtc-bounds", "format": "pvtc", "expect": "bounds", "tolerance_lsb": 2}
  ]})";

// The driver of this run: llvmpipe, or softpipe where PVTC_TEST_DRIVER says so (CTest's second run).
bool test_on_softpipe() {
  const char* env = std::getenv("PVTC_TEST_DRIVER");
  return env && std::string_view(env) == "softpipe";
}

std::unique_ptr<Backend> test_driver() {
  gpu::ContextOptions copt;
  copt.driver = test_on_softpipe() ? gpu::MesaDriver::Softpipe : gpu::MesaDriver::Llvmpipe;
  return conform_gl::make_backend(copt);
}

const CaseResult& find(const SuiteResult& r, const std::string& name) {
  for (const auto& c : r.cases)
    if (c.name == name) return c;
  FAIL("no case " << name);
  throw;
}

}  // namespace

TEST_CASE("conformance under the identified model: bit-exact, and failing at decode under another profile",
          "[conform][gl][softpipe]") {
  const bool softpipe = test_on_softpipe();
  const std::string want = softpipe ? "softpipe" : "llvmpipe";
  const Suite suite = parse_suite(kSuite, "gl-test.json");
  const auto driver = test_driver();
  REQUIRE(driver->description().find(want) != std::string::npos);

  const SuiteResult exact = run_suite(suite, *driver);
  CHECK(exact.reference_model == reference::driver_model(want).describe());  // softpipe: with its defect
  REQUIRE(exact.cases.size() == 5);
  for (const auto& c : exact.cases) {
    INFO(c.name << ": " << c.message);
    CHECK(c.verdict == CaseVerdict::BitExact);
  }
  CHECK(exact.passed());

  RunOptions opt;
  opt.reference_profile = softpipe ? DecodeProfile::Llvmpipe : DecodeProfile::Ideal;
  opt.filter = "frame-*";
  const SuiteResult ideal = run_suite(suite, *driver, opt);
  REQUIRE(ideal.cases.size() == 4);
  CHECK(!ideal.passed());
  CHECK(find(ideal, "frame-raw").verdict == CaseVerdict::BitExact);
  for (const char* name : {"frame-pvtc", "frame-epvtc"}) {
    const CaseResult& c = find(ideal, name);
    INFO(name << ": " << c.message);
    CHECK(c.verdict == CaseVerdict::Failed);
    CHECK(c.first_stage == reference::Stage::Decode);
    REQUIRE(!c.stages.empty());
    CHECK(!c.stages[0].exact);
    // Of the driver's stages only decode differs; the frame's readout at the worst pixel then differs
    // downstream of it (the reference filters texels it decoded otherwise), never upstream.
    for (size_t i = 1; i < c.stages.size(); ++i) {
      INFO(reference::to_string(c.stages[i].stage) << " (" << c.stages[i].probe << "): " << c.stages[i].detail);
      if (c.stages[i].probe == "readout")
        CHECK(c.stages[i].stage > reference::Stage::Decode);
      else
        CHECK(c.stages[i].exact);
    }
    for (const StepResult& st : c.steps) {  // each differing step is diagnosed at its worst pixel
      CHECK(bool(st.diagnosis) == (st.differing_pixels > 0));
      if (!st.diagnosis) continue;
      CHECK(st.diagnosis->pixel.difference == int(st.metrics.max.error));
      CHECK(!st.diagnosis->samples.empty());
      CHECK(!st.diagnosis->blocks.empty());
      CHECK(st.diagnosis->block_command.empty());  // no RunOptions::case_files, no container to open
    }
  }

  // A case that asks only for bounds passes: ideal and llvmpipe differ by at most 1 LSB per texel, inside the
  // D3D11 bound, and the frames by no more than the tolerance.
  const CaseResult& bounded = find(ideal, "frame-pvtc-bounds");
  INFO(bounded.message);
  CHECK(bounded.verdict == CaseVerdict::WithinBounds);
  CHECK(bounded.first_stage == reference::Stage::Decode);

  // The reports carry the verdicts and stages.
  const std::string junit = to_junit(ideal), html = to_html(ideal), json = to_json(ideal);
  CHECK(junit.find("failures=\"2\"") != std::string::npos);
  CHECK(junit.find("<failure type=\"decode\"") != std::string::npos);
  CHECK(html.find("data:image/png;base64,iVBORw0KGgo") != std::string::npos);  // PNG signature, base64
  CHECK(json.find("\"first_stage\": \"decode\"") != std::string::npos);
}

// The frame's own evidence on an unfaulted driver: the upload reads back as the file's bytes, and the slice
// shader's values at a pixel are the reference's, slice for slice — so a finding always means a difference.
// Each value then altered by one bit must be named at its stage (tests/fault/gl_faults.sh does the same
// through real faults).
TEST_CASE("the frame's upload and slice readouts agree with the reference; an altered value names its stage",
          "[conform][gl][softpipe]") {
  const bool softpipe = test_on_softpipe();
  const auto driver = test_driver();
  const reference::DriverModel& model = reference::driver_model(softpipe ? "softpipe" : "llvmpipe");
  data::GenerateOptions g;
  g.size = {21, 18, 7};
  g.steps = 3;
  const Animation a = quantize(data::generate("jet", g));
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (auto layers : {reference::LayerInterpolation::Fixed8, reference::LayerInterpolation::Float}) {
      if (f == Format::Raw && layers == reference::LayerInterpolation::Float) continue;
      EncodeOptions eo;
      eo.format = f;
      eo.profile = model.decode;
      std::vector<std::span<const uint8_t>> steps;
      for (uint32_t ch = 0; ch < format_info(f).steps_per_group; ++ch) steps.push_back(a.step(ch));
      const std::vector<uint8_t> payload = encode_group(eo, a.extent, steps);
      reference::SceneParams p;
      p.rotation_deg = {25, 40, 5};
      p.width = 40, p.height = 32;
      p.layers = layers;
      p.step = f == Format::Raw ? 0 : 1;
      const uint32_t channel = f == Format::Raw ? 0 : 1;
      const reference::Scene scene =
          reference::make_scene(a.extent, a.spacing, reference::resolve_transfer_function("fire"), p);
      const auto volume = reference::frame_volume_group(f, a.extent, payload, channel, model.decode);
      INFO(to_string(f) << ", layers " << reference::to_string(layers));
      CHECK(!check_upload(f, a.extent, 0, payload, driver->uploaded(f, a.extent, payload)));
      for (auto [px, py] : {std::pair<uint32_t, uint32_t>{20, 16}, {13, 21}, {0, 0}}) {
        auto readout = driver->readout(scene, f, a.extent, payload, channel, px, py);
        REQUIRE(readout.size() == reference::slice_geometry(scene).slices.size());
        const auto none = check_readout(scene, volume, model, f, readout, px, py);
        CHECK(!none);
        if (none) UNSCOPED_INFO(none->detail);
        if (px != 20) continue;
        // Alter one value of the first slice inside the volume.
        size_t k = 0;
        while (k < readout.size() && !readout[k].inside()) ++k;
        REQUIRE(k < readout.size());
        auto altered = [&](int value, reference::Stage want) {
          auto r = readout;
          r[k].bits[value] ^= 1u << 23;  // a bit of every value's mantissa or index fields
          const auto found = check_readout(scene, volume, model, f, r, px, py);
          REQUIRE(found);
          INFO(found->detail);
          CHECK(found->stage == want);
        };
        altered(reference::kReadVy, reference::Stage::Coordinates);
        altered(reference::kReadTz, reference::Stage::Coordinates);
        if (f != Format::Raw) altered(reference::kReadLayer, reference::Stage::Layer);
        if (f != Format::Raw) altered(reference::kReadFiltered, reference::Stage::Filter);
        altered(reference::kReadValue, f == Format::EPVTC  ? reference::Stage::Ccc
                                       : f == Format::PVTC ? reference::Stage::Layer
                                                           : reference::Stage::Filter);
      }
    }
}

// A raw volume wider than 32 voxels: on softpipe its frames are a known defect (identical to the row with
// softpipe-3d-stale-tile, different without it), its slice readouts follow the defect's model sample for
// sample and, held to the row without the defect, differ at the filter stage; on llvmpipe it is bit-exact.
// A fails list that expects the defect accepts the softpipe run and names the llvmpipe one an unexpected pass.
TEST_CASE("a raw volume wider than 32 voxels: softpipe's known defect, modelled and expected",
          "[conform][gl][softpipe]") {
  const bool softpipe = test_on_softpipe();
  const auto driver = test_driver();
  const reference::DriverModel& model = reference::driver_model(softpipe ? "softpipe" : "llvmpipe");
  const Suite suite = parse_suite(R"({"name": "wide", "cases": [
      {"name": "frame-raw-wide", "format": "raw", "dataset": "head", "size": [40, 32, 24], "steps": 1,
       "render_steps": [0], "tf": "ct", "image": [48, 40], "rotate": [20, 35, 10]}]})",
                                  "wide.json");
  RunOptions opt;
  opt.reference_model = model;
  SuiteResult r = run_suite(suite, *driver, opt);
  REQUIRE(r.cases.size() == 1);
  const CaseResult& c = r.cases[0];
  INFO(c.message);
  CHECK(c.verdict == (softpipe ? CaseVerdict::KnownDefect : CaseVerdict::BitExact));
  if (softpipe) {
    CHECK(c.first_stage == reference::Stage::Filter);
    CHECK(c.defects == model.defects);
    REQUIRE(c.steps.size() == 1);
    CHECK(c.steps[0].differing_pixels > 0);  // against the row without the defect
    REQUIRE(c.steps[0].diagnosis);
  }
  CHECK(r.passed() == !softpipe);  // a known defect is a failure without a fails list
  apply_fails_list(r, parse_fails_list("frame-raw-wide known-defect softpipe-3d-stale-tile\n", "list"));
  CHECK(r.passed());
  CHECK(r.clean() == softpipe);  // llvmpipe: an unexpected pass

  // The readouts of a differing pixel: the row with the defect explains every slice, the row without it
  // finds the filter stage.
  if (!softpipe) return;
  const FrameCase& fc = *c.frame;
  const Animation a = case_animation(fc);
  const reference::Scene scene = case_scene(fc, a, 0);
  const auto volume = reference::frame_volume_raw(a.extent, a.step(0));
  const WorstPixel wp = *worst_pixel(c.steps[0].reference, c.steps[0].driver);
  const uint32_t px = wp.x, py = scene.height - 1 - wp.y;
  const auto readout = driver->readout(scene, Format::Raw, a.extent, a.step(0), 0, px, py);
  const auto with = check_readout(scene, volume, model, Format::Raw, readout, px, py);
  CHECK_FALSE(with);
  if (with) UNSCOPED_INFO(with->detail);
  const auto without = check_readout(scene, volume, model.without_defects(), Format::Raw, readout, px, py);
  REQUIRE(without);
  INFO(without->detail);
  CHECK(without->stage == reference::Stage::Filter);
  CHECK_THAT(without->detail, Catch::Contains("taps x 31-32"));
}

}  // namespace pvtc::conform
