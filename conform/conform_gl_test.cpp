// The conformance runner on llvmpipe, and on softpipe in the second run (label gl, conformance; PVTC_TEST_DRIVER
// as in gpu/gl_test_context.h): the probes identify the driver's model and the reference follows it, so frame
// cases are bit-exact; told to decode with the other software driver's profile instead, the compressed cases
// must fail at "decode" while the raw case (no decode stage) stays bit-exact. This is what shows the suite
// can fail.
#include <cstdlib>
#include <string_view>

#include <catch2/catch.hpp>

#include "conform/report.h"
#include "conform/runner.h"
#include "conform/suite.h"
#include "gpu/context.h"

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

const CaseResult& find(const SuiteResult& r, const std::string& name) {
  for (const auto& c : r.cases)
    if (c.name == name) return c;
  FAIL("no case " << name);
  throw;
}

}  // namespace

TEST_CASE("conformance under the identified model: bit-exact, and failing at decode under another profile",
          "[conform][gl][softpipe]") {
  const char* env = std::getenv("PVTC_TEST_DRIVER");
  const bool softpipe = env && std::string_view(env) == "softpipe";
  const std::string want = softpipe ? "softpipe" : "llvmpipe";
  const Suite suite = parse_suite(kSuite, "gl-test.json");
  gpu::ContextOptions copt;
  copt.driver = softpipe ? gpu::MesaDriver::Softpipe : gpu::MesaDriver::Llvmpipe;
  const auto driver = make_gl_driver(copt);
  REQUIRE(driver->description().find(want) != std::string::npos);

  const SuiteResult exact = run_suite(suite, *driver);
  CHECK(exact.reference_model == want);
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
      if (c.stages[i].probe == "readout") CHECK(c.stages[i].stage > reference::Stage::Decode);
      else CHECK(c.stages[i].exact);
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

}  // namespace pvtc::conform
