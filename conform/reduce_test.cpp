// pvtc reduce without GL (conform/reduce.h): drivers made of the reference itself, one drawing softpipe's
// row with its defect (so a wide raw case is a known defect, as on softpipe), one that draws a different
// frame each time, one that draws the defect-free frame. The reduction keeps the symptom and reaches the
// sizes a bug report wants; a passing case and a non-deterministic one are said to be so.
#include <catch2/catch.hpp>

#include <random>

#include "conform/reduce.h"
#include "conform/repro.h"
#include "reference/renderer.h"
#include "tests/support/temp_dir.h"

namespace pvtc::conform {
namespace {

// Renders with the reference under `model`; `noise` adds a random change to one pixel of every frame.
class ReferenceBackend final : public Backend {
 public:
  ReferenceBackend(reference::DriverModel model, bool noise) : model_(model), noise_(noise) {}
  std::string description() const override { return "reference as a driver (" + model_.describe() + ")"; }
  std::vector<uint8_t> render(const reference::Scene& scene, Format format, Extent3 extent,
                              std::span<const uint8_t> payload, uint32_t channel) override {
    reference::RenderOptions ro;
    ro.model = model_;
    std::vector<uint8_t> img =
        reference::render_frame(scene, reference::FrameGroup{format, extent, payload, channel}, ro);
    if (noise_) img[rng_() % img.size()] ^= uint8_t(1 + rng_() % 255);
    return img;
  }
  gpu::ProbeResult probe(const std::string& name, const gpu::ProbeOptions&) override {
    gpu::ProbeResult r;
    r.name = name;
    return r;
  }
  std::vector<uint8_t> uploaded(Format, Extent3, std::span<const uint8_t>) override { return {}; }
  std::vector<reference::SliceReadout> readout(const reference::Scene&, Format, Extent3, std::span<const uint8_t>,
                                               uint32_t, uint32_t, uint32_t) override {
    return {};
  }

 private:
  reference::DriverModel model_;
  bool noise_;
  std::mt19937 rng_{3};
};

FrameCase wide_raw() {
  FrameCase c;
  c.dataset = "head";
  c.size = {40, 32, 24};
  c.steps = 1;
  c.render_steps = {0};
  c.format = Format::Raw;
  c.tf = "ct";
  return c;
}

}  // namespace

TEST_CASE("reduce: a known defect shrinks to a handful of voxels and pixels and keeps its stage", "[conform][reduce]") {
  const reference::DriverModel& softpipe = reference::driver_model("softpipe");
  ReferenceBackend driver(softpipe, false);
  std::vector<std::string> log;
  ReduceOptions opt;
  opt.log = [&](const std::string& l) { log.push_back(l); };
  const ReduceResult r = reduce_case(wide_raw(), driver, softpipe, opt);
  INFO(r.message);
  REQUIRE(r.status == ReduceStatus::Reduced);
  CHECK(r.symptom.verdict == CaseVerdict::KnownDefect);
  CHECK(r.symptom.stage == reference::Stage::Filter);
  CHECK(r.symptom.defects == softpipe.defects);
  CHECK(symptom_of(r.result) == r.symptom);
  CHECK(r.reduced.size.voxels() <= 4096);
  CHECK(r.reduced.size.x >= 33);  // the defect needs two x tiles
  CHECK(r.reduced.drawn_width() * r.reduced.drawn_height() <= 64);
  CHECK(r.reduced.animation);
  CHECK(r.reduced.animation->step_count() == 1);
  CHECK_FALSE(r.pixels.empty());
  CHECK(log == r.steps);
  CHECK(r.runs <= opt.max_runs);
  // The same case judged again, from its own data: still the known defect.
  CHECK(symptom_of(run_frame(r.reduced, driver, softpipe)) == r.symptom);
  // The folder: data, container, suite file, pixels; no repro.c without the driver's readouts.
  test::TempDir tmp;
  const auto files = write_reproducer(tmp.path(), r, {"suite unit", "wide", "softpipe", driver.description()});
  for (const char* f : {"data.nrrd", "case.pvtc", "suite.json", "pixels.txt", "README.md"})
    CHECK(std::filesystem::exists(tmp / f));
  CHECK_FALSE(std::filesystem::exists(tmp / "repro.c"));
  // The suite file runs the reduced case again from the NRRD beside it.
  const Suite again = load_suite(tmp / "suite.json");
  REQUIRE(again.cases.size() == 1);
  CHECK(symptom_of(run_frame(again.cases[0].frame, driver, softpipe)) == r.symptom);
}

TEST_CASE("reduce: a case that passes, and one the driver does not draw the same twice, are not reduced",
          "[conform][reduce]") {
  const reference::DriverModel& softpipe = reference::driver_model("softpipe");
  ReferenceBackend clean(softpipe.without_defects(), false);
  const ReduceResult passes = reduce_case(wide_raw(), clean, softpipe.without_defects());
  CHECK(passes.status == ReduceStatus::Passes);
  CHECK_THAT(passes.message, Catch::Contains("nothing to reduce"));
  ReferenceBackend noisy(softpipe, true);
  const ReduceResult random = reduce_case(wide_raw(), noisy, softpipe);
  CHECK(random.status == ReduceStatus::NotDeterministic);
  CHECK_THAT(random.message, Catch::Contains("not deterministic"));
}

}  // namespace pvtc::conform
