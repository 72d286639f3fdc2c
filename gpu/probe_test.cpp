#include <catch2/catch.hpp>

#include "gpu/probe.h"
#include "gpu/llvmpipe_context_test.h"

using namespace pvtc::gpu;

namespace {

ProbeResult run(const char* name) {
  const ProbeInfo* p = find_probe(name);
  REQUIRE(p);
  ProbeOptions opt;
  opt.samples = 4096;
  return p->run(test::llvmpipe_context(), opt);
}

void require_exact(const ProbeResult& r, const char* case_name) {
  const ProbeCase* c = r.find(case_name);
  INFO("case " << case_name);
  REQUIRE(c);
  INFO(c->mismatches << " of " << c->samples << " samples differ; worst: " << c->worst);
  CHECK(c->samples > 0);
  CHECK(c->exact());
}

void require_all_modelled_exact(const ProbeResult& r) {
  for (const auto& c : r.cases)
    if (c.must_match) require_exact(r, c.name.c_str());
  CHECK(r.passed);
}

}  // namespace

TEST_CASE("llvmpipe bilinear RGBA8 filtering equals the fixed-point model", "[gl][probe]") {
  const ProbeResult r = run("bilinear");
  require_exact(r, "rgba8 13x7 linear clamp_to_edge vs fixed-point model");
  require_exact(r, "rgba8 16x8 linear repeat vs fixed-point model");
  require_exact(r, "rgba8 13x7 linear repeat vs fixed-point model");  // the fract path of non-power-of-two REPEAT
  require_exact(r, "rgba8 13x7 nearest clamp_to_edge vs fixed-point model");
  require_exact(r, "rgba8 13x7 nearest repeat vs fixed-point model");
  require_exact(r, "dxt1 20x12 linear clamp_to_edge vs fixed-point model");  // decode (llvmpipe), then filter
  require_exact(r, "dxt3 20x12 linear clamp_to_edge vs fixed-point model");
  require_exact(r, "rgba8 13x7 linear clamp_to_edge vs d3d11-minimum bounds");  // the bounds admit llvmpipe
  require_all_modelled_exact(r);
  // The float model does not describe llvmpipe: the fixed-point model is needed.
  CHECK(!r.find("rgba8 13x7 linear clamp_to_edge vs float model, rounded")->exact());
}

TEST_CASE("llvmpipe R8 3D trilinear filtering equals the fixed-point model", "[gl][probe]") {
  const ProbeResult r = run("trilinear");
  require_exact(r, "r8 20x17x13 linear clamp_to_edge vs fixed-point model");
  require_exact(r, "r8 20x17x13 linear repeat vs fixed-point model");
  require_exact(r, "r8 20x17x13 linear clamp_to_edge vs d3d11-minimum bounds");
  require_all_modelled_exact(r);
}

TEST_CASE("llvmpipe selects array layers by RNE, not floor(r + 0.5)", "[gl][probe]") {
  const ProbeResult r = run("layer");
  require_exact(r, "nearest vs RNE(r)");
  require_exact(r, "linear vs RNE(r)");
  CHECK(!r.find("nearest vs floor(r + 0.5) (GL spec)")->exact());
  require_all_modelled_exact(r);
}

TEST_CASE("llvmpipe 1D transfer-function lookup equals the fixed-point model", "[gl][probe]") {
  require_all_modelled_exact(run("transfer"));
}

TEST_CASE("llvmpipe output conversion and blending equal the M(a, b) model", "[gl][probe]") {
  const ProbeResult r = run("blend");
  require_exact(r, "output conversion vs clamp(RNE(x * 255))");
  require_exact(r, "(ONE, ONE_MINUS_SRC_ALPHA) vs M(a, b) model");
  require_exact(r, "(SRC_ALPHA, ONE_MINUS_SRC_ALPHA) vs M(a, b) model");
  CHECK(!r.find("(ONE, ONE_MINUS_SRC_ALPHA) vs round(a*b/255)")->exact());
  require_all_modelled_exact(r);
}

TEST_CASE("llvmpipe decodes S3TC exactly as profile llvmpipe", "[gl][probe]") {
  const ProbeResult r = run("s3tc");
  for (const char* c : {"dxt1 texelFetch vs llvmpipe", "dxt1 glGetTexImage vs llvmpipe", "dxt3 texelFetch vs llvmpipe",
                        "dxt3 glGetTexImage vs llvmpipe"})
    require_exact(r, c);
  CHECK(!r.find("dxt1 texelFetch vs ideal")->exact());
  CHECK(r.passed);
}

TEST_CASE("llvmpipe does not fuse a*b + c under precise", "[gl][probe]") {
  const ProbeResult r = run("fp32");
  require_exact(r, "precise a*b + c vs unfused");
  CHECK(!r.find("precise a*b + c vs fused")->exact());
  require_all_modelled_exact(r);
}
