// conform/report.h without a driver: the HTML opens with the summary matrix and lists the failing cases (with
// their diagnoses) before the passing ones; result.json carries what the matrix and the diagnoses need, and
// read_result() brings a run back, so several runs combine into one page with a column each.
#include <catch2/catch.hpp>

#include "conform/report.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

namespace pvtc::conform {
namespace {

compare::Image flat(int v) {
  compare::Image img(4, 3, 4, compare::SampleType::u8);
  for (float& s : img.samples()) s = float(v);
  return img;
}

SuiteResult sample_run(const std::string& driver, bool fail) {
  SuiteResult r;
  r.suite = "unit";
  r.driver = driver;
  r.reference_model = "llvmpipe";
  r.identification = "driver model llvmpipe";
  CaseResult raw;
  raw.name = "frame-raw";
  raw.verdict = CaseVerdict::BitExact;
  raw.frame = FrameCase{};
  raw.frame->format = Format::Raw;
  raw.steps.push_back({});
  CaseResult pv;
  pv.name = "frame-pvtc";
  pv.frame = FrameCase{};
  pv.frame->dataset = "jet";
  pv.verdict = fail ? CaseVerdict::Failed : CaseVerdict::BitExact;
  StepResult s;
  s.step = 1;
  if (fail) {
    pv.first_stage = reference::Stage::Decode;
    pv.message = "differs";
    s.reference = flat(10);
    s.driver = flat(12);
    s.difference = flat(0);
    s.differing_pixels = s.metrics.fail.pixels = 12;
    PixelDiagnosis d;
    d.pixel = {2, 1, 0, 2};
    d.reference = {10, 10, 10, 10};
    d.driver = {12, 12, 12, 12};
    d.samples.push_back(
        {7, {0.5f, 0.25f, 0.75f}, {0, 3, 2, 5}, 100.5f, 99.0f, {1, 2, 3, 4}, {5, 6, 7, 8}, {2, 0, 0, 0}});
    d.blocks.push_back({{0, 3, 2, 5}, 1, 2.0});
    set_container(d, "rep/cases/frame-pvtc.pvtc", DecodeProfile::Ideal);
    d.block_map = flat(200);  // the slice's per-block error map
    d.block_map_slice = 5;
    s.diagnosis = d;
    StageCheck up;  // the frame's decode check names the block the driver holds otherwise
    up.stage = reference::Stage::Decode;
    up.probe = "upload";
    up.exact = up.within_bounds = false;
    up.block = BlockRef{0, 1, 1, 2};
    pv.stages.push_back(up);
  }
  pv.steps.push_back(std::move(s));
  CaseResult probe;
  probe.name = "probe-s3tc";
  probe.kind = Case::Kind::Probe;
  probe.verdict = CaseVerdict::BitExact;
  probe.probe = gpu::ProbeResult{};
  probe.probe->name = "s3tc";
  r.cases = {std::move(raw), std::move(pv), std::move(probe)};
  return r;
}

}  // namespace

TEST_CASE("report: the summary matrix first, then the failing cases with the worst pixel and the block command",
          "[conform][report]") {
  const SuiteResult r = sample_run("gl: llvmpipe (LLVM 15.0.6, 256 bits), 4.5", true);
  CHECK(matrix_column(r) == "llvmpipe");
  CHECK(matrix_format(r.cases[1]) == "pvtc");
  CHECK(matrix_parameter(r.cases[1]) == "jet 24x20x8");
  CHECK(matrix_format(r.cases[2]) == "probe");
  const std::string html = to_html(r);
  const size_t matrix = html.find("<table class=\"matrix\">"),
               failing = html.find("<h2>Failing cases and known defects</h2>"), all = html.find("All cases</h2>");
  REQUIRE(matrix != std::string::npos);
  REQUIRE(failing != std::string::npos);
  REQUIRE(all != std::string::npos);
  CHECK(matrix < failing);
  CHECK(failing < all);
  CHECK(html.find("<td class=\"cell failed\"", matrix) < failing);  // the pvtc row's cell
  CHECK(html.find("<td class=\"cell bit-exact\"", matrix) < failing);
  // The failing case's section: worst pixel, trace row, block and command.
  CHECK(html.find("Worst pixel (2, 1)", failing) < all);
  CHECK(html.find("<td><b>3,2,5</b></td>", failing) < all);  // the trace row of the block named first
  CHECK(html.find("pvtc block rep/cases/frame-pvtc.pvtc --group 0 --block 3,2,5 --profile ideal", failing) < all);
  CHECK(html.find("pvtc block rep/cases/frame-pvtc.pvtc --group 0 --block 1,1,2 --profile llvmpipe", failing) < all);
  CHECK(html.find("per-block error, slice 5", failing) < all);  // the block map, with the block outlined
  // In the table of every case, the failed one comes first.
  CHECK(html.find(">frame-pvtc<", all) < html.find(">frame-raw<", all));
}

TEST_CASE("report: result.json read back, and two runs combined into one matrix", "[conform][report]") {
  test::TempDir tmp;
  write_reports(tmp / "a", sample_run("gl: llvmpipe (LLVM 15.0.6, 256 bits), 4.5", true));
  write_reports(tmp / "b", sample_run("gl: softpipe, 3.3", false));
  CHECK(std::filesystem::exists(tmp / "a/images/frame-pvtc-step1-driver.png"));
  CHECK(!std::filesystem::exists(tmp / "b/images"));
  const SuiteResult a = read_result(tmp / "a/result.json");
  const SuiteResult b = read_result(tmp / "b/result.json");
  REQUIRE(a.cases.size() == 3);
  const CaseResult& c = a.cases[1];
  CHECK(c.verdict == CaseVerdict::Failed);
  CHECK(c.first_stage == reference::Stage::Decode);
  REQUIRE(c.frame);
  CHECK(c.frame->dataset == "jet");
  REQUIRE(c.steps.size() == 1);
  CHECK(c.steps[0].differing_pixels == 12);
  CHECK(c.steps[0].driver.width() == 4);
  CHECK(c.steps[0].driver.at(0, 0, 0) == 12);
  REQUIRE(c.steps[0].diagnosis);
  CHECK(c.steps[0].diagnosis->block_command ==
        "pvtc block rep/cases/frame-pvtc.pvtc --group 0 --block 3,2,5 --profile ideal");
  CHECK(c.steps[0].diagnosis->samples.at(0).block.bx == 3);
  CHECK(std::filesystem::exists(tmp / "a/images/frame-pvtc-step1-blockmap.png"));
  CHECK(c.steps[0].diagnosis->block_map.width() == 4);
  CHECK(c.steps[0].diagnosis->block_map_slice == 5);
  CHECK(a.cases[2].probe->name == "s3tc");
  REQUIRE(c.stages.size() == 1);
  REQUIRE(c.stages[0].block);
  CHECK(c.stages[0].block->z == 2);
  CHECK(c.stages[0].probe == "upload");

  const std::vector<SuiteResult> runs{a, b};
  const std::string html = to_html(runs);
  CHECK(html.find("<th>llvmpipe<br>") != std::string::npos);
  CHECK(html.find("<th>softpipe<br>") != std::string::npos);
  CHECK(html.find("frame-pvtc <small>on llvmpipe</small>") != std::string::npos);
  CHECK_THROWS_AS(read_result(tmp / "a/junit.xml"), FileError);
}

}  // namespace pvtc::conform
