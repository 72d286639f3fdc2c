// Probe verdicts without a GL context: a probe's verdict is decided by its cases' roles and models, never by
// their display names (renaming a case keeps every verdict), and identify_driver() puts stage verdicts
// together into the driver-model row they match.
#include <catch2/catch.hpp>

#include "gpu/probe.h"

namespace pvtc::gpu {
namespace {

ProbeCase make_case(std::string name, std::string model, uint64_t mismatches) {
  CaseRecorder rec(std::move(name), std::move(model));
  ProbeCase c = rec.finish();
  c.samples = 100;
  c.mismatches = mismatches;
  return c;
}

// A filter probe on which the driver is fixed8, not float32, and within the bounds; an informational case
// differs too (it decides nothing).
ProbeResult filter_probe() {
  ProbeResult r = new_result("bilinear", "test", reference::Stage::Filter);
  r.cases = {make_case("a vs fixed8", "fixed8", 0), make_case("b vs float32", "float32", 7),
             make_case("c vs d3d11-minimum bounds", std::string(kBoundsModel), 0),
             make_case("d vs exact float", "", 40)};
  settle(r, {"fixed8", "float32"});
  return r;
}

}  // namespace

TEST_CASE("a probe case's role comes from its model, and verdicts read roles and models only", "[probe]") {
  const ProbeResult r = filter_probe();
  CHECK(r.cases[0].role == CaseRole::Model);
  CHECK(r.cases[2].role == CaseRole::Bound);
  CHECK(r.cases[3].role == CaseRole::Info);
  CHECK(r.model_matches("fixed8"));
  CHECK_FALSE(r.model_matches("float32"));
  CHECK(r.bounds_match());
  CHECK(r.matched == std::vector<std::string>{"fixed8"});
  CHECK(r.passed);

  ProbeResult renamed = filter_probe();
  for (auto& c : renamed.cases) c.name = "renamed " + std::to_string(c.samples) + " " + c.name.substr(2);
  std::swap(renamed.cases[0].name, renamed.cases[2].name);  // a bound case now named like a model case
  settle(renamed, {"fixed8", "float32"});
  CHECK(renamed.matched == r.matched);
  CHECK(renamed.closest == r.closest);
  CHECK(renamed.model_matches("fixed8") == r.model_matches("fixed8"));
  CHECK(renamed.bounds_match() == r.bounds_match());

  // A differing bound case breaks the bounds whatever it is called; an informational one breaks nothing.
  renamed.cases[2].mismatches = 1;
  CHECK_FALSE(renamed.bounds_match());
  renamed.cases[2].mismatches = 0;
  renamed.cases[3].mismatches = 1000;
  settle(renamed, {"fixed8", "float32"});
  CHECK(renamed.passed);
}

TEST_CASE("identify_driver names the row whose every measured stage matches", "[probe]") {
  ProbeResult layer = new_result("layer", "test", reference::Stage::Layer);
  layer.cases = {make_case("x", "rne", 0), make_case("y", "half-up", 5)};
  settle(layer, {"rne", "half-up"});
  const DriverIdentification id = identify_driver({filter_probe(), layer});
  REQUIRE(id.model);
  CHECK(std::string(id.model->name) == "llvmpipe");  // fixed8 filter, RNE layers

  layer.cases = {make_case("x", "rne", 5), make_case("y", "half-up", 0)};
  settle(layer, {"rne", "half-up"});
  const DriverIdentification mixed = identify_driver({filter_probe(), layer});
  CHECK_FALSE(mixed.model);  // fixed8 with half-up layers is no row
  REQUIRE(mixed.closest);
  CHECK(mixed.differing_stages == 1);
}

}  // namespace pvtc::gpu
