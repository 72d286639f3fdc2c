// Fails lists (conform/expectations.h): the file's lines, what a case's verdict comes to against them (expected,
// new failure, unexpected pass), and how JUnit shows each.
#include <catch2/catch.hpp>

#include "conform/expectations.h"
#include "conform/report.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

namespace pvtc::conform {
namespace {

constexpr reference::DefectSet kStaleTile{reference::DefectId::SoftpipeStaleTile3d};

CaseResult result(std::string name, CaseVerdict v, reference::DefectSet defects = {}) {
  CaseResult c;
  c.name = std::move(name);
  c.verdict = v;
  c.defects = defects;
  c.first_stage = v == CaseVerdict::BitExact ? reference::Stage::None : reference::Stage::Filter;
  c.outcome = plain_outcome(v);
  return c;
}

}  // namespace

TEST_CASE("a fails list names cases or globs with 'failed' or 'known-defect DEFECT'", "[conform][expect]") {
  const FailsList l = parse_fails_list(R"(# a comment
probe-trilinear   known-defect softpipe-3d-stale-tile   # the probe
frame-real-raw/*  known-defect softpipe-3d-stale-tile

frame-broken      failed
)",
                                       "list.txt");
  REQUIRE(l.entries.size() == 3);
  CHECK(l.entries[0].known_defect);
  CHECK(l.entries[0].defects == kStaleTile);
  CHECK(l.entries[1].line == 3);
  CHECK_FALSE(l.entries[2].known_defect);
  CHECK(l.find("frame-real-raw/vortex-128x128x128") == &l.entries[1]);
  CHECK(l.find("frame-raw") == nullptr);
  CHECK(l.entries[0].to_string() == "known-defect softpipe-3d-stale-tile");

  const auto error_of = [](const char* text) {
    try {
      parse_fails_list(text, "bad.txt");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error_of("a\n"), Catch::Contains("bad.txt") && Catch::Contains("line 1"));
  CHECK_THAT(error_of("\n\na known-defect\n"), Catch::Contains("line 3") && Catch::Contains("names no defect"));
  CHECK_THAT(error_of("a known-defect nope\n"),
             Catch::Contains("unknown defect 'nope'") && Catch::Contains("softpipe-3d-stale-tile"));
  CHECK_THAT(error_of("a flaky\n"), Catch::Contains("unknown expectation 'flaky'"));
  CHECK_THAT(error_of("a failed twice\n"), Catch::Contains("takes nothing after it"));
  CHECK_THROWS_AS(load_fails_list("/nonexistent/list.txt"), FileError);
}

TEST_CASE("against a fails list: expected, new failure, unexpected pass", "[conform][expect]") {
  SuiteResult r;
  r.suite = "unit";
  r.cases = {result("probe-trilinear", CaseVerdict::KnownDefect, kStaleTile),  // expected
             result("frame-real-raw/a", CaseVerdict::BitExact),                // expected a defect: fixed
             result("frame-real-raw/b", CaseVerdict::Failed),                  // expected a defect, failed
             result("frame-raw", CaseVerdict::KnownDefect, kStaleTile),        // not listed
             result("frame-broken", CaseVerdict::Failed),                      // expected
             result("frame-fine", CaseVerdict::BitExact)};
  // Without a list every known defect is a failure.
  CHECK_FALSE(r.passed());
  CHECK(r.count(Outcome::Failure) == 4);
  apply_fails_list(r, parse_fails_list("probe-trilinear known-defect softpipe-3d-stale-tile\n"
                                       "frame-real-raw/* known-defect softpipe-3d-stale-tile\n"
                                       "frame-broken failed\n",
                                       "list.txt"));
  CHECK(r.fails_list == "list.txt");
  CHECK(r.cases[0].outcome == Outcome::Expected);
  CHECK(r.cases[1].outcome == Outcome::UnexpectedPass);
  CHECK(r.cases[2].outcome == Outcome::NewFailure);
  CHECK(r.cases[3].outcome == Outcome::NewFailure);
  CHECK(r.cases[3].expected.empty());
  CHECK(r.cases[4].outcome == Outcome::Expected);
  CHECK(r.cases[5].outcome == Outcome::Pass);
  CHECK(r.cases[1].expected == "known-defect softpipe-3d-stale-tile");
  CHECK_FALSE(r.passed());

  // JUnit: an expected failure is a skipped test of type expected-failure, never a plain pass; new failures
  // and unexpected passes are failures.
  const std::string xml = to_junit(r);
  CHECK(xml.find("failures=\"3\"") != std::string::npos);
  CHECK(xml.find("skipped=\"2\"") != std::string::npos);
  CHECK(xml.find("<skipped type=\"expected-failure\" message=\"expected (list.txt: known-defect "
                 "softpipe-3d-stale-tile)") != std::string::npos);
  CHECK(xml.find("<failure type=\"unexpected-pass\"") != std::string::npos);
  CHECK(xml.find("not in the fails list (expected: pass)") != std::string::npos);

  // Only the passes the list did not expect left: passed, but not clean (exit 1).
  SuiteResult fixed;
  fixed.cases = {result("frame-real-raw/a", CaseVerdict::BitExact), result("frame-fine", CaseVerdict::BitExact)};
  apply_fails_list(fixed, parse_fails_list("frame-real-raw/* known-defect softpipe-3d-stale-tile\n", "l"));
  CHECK(fixed.passed());
  CHECK_FALSE(fixed.clean());
  SuiteResult as_listed;
  as_listed.cases = {result("probe-trilinear", CaseVerdict::KnownDefect, kStaleTile)};
  apply_fails_list(as_listed, parse_fails_list("probe-trilinear known-defect softpipe-3d-stale-tile\n", "l"));
  CHECK(as_listed.clean());
}

TEST_CASE("a known defect in the report: its verdict, the defect's words and the reduce command",
          "[conform][expect][report]") {
  SuiteResult r;
  r.suite = "default";
  r.suite_option = "default";
  r.driver_option = "softpipe";
  r.driver = "gl: softpipe, OpenGL 3.3";
  r.reference_model = "softpipe with defect softpipe-3d-stale-tile";
  CaseResult c = result("frame-raw-wide", CaseVerdict::KnownDefect, kStaleTile);
  c.frame = FrameCase{};
  c.frame->format = Format::Raw;
  r.cases = {c};
  const std::string json = to_json(r);
  CHECK(json.find("\"verdict\": \"known-defect\"") != std::string::npos);
  CHECK(json.find("\"known-defect\": 1") != std::string::npos);
  CHECK(json.find("pvtc reduce --suite default --case frame-raw-wide --driver softpipe -o reduce-frame-raw-wide") !=
        std::string::npos);
  const std::string html = to_html(r);
  CHECK(html.find("known-defect softpipe-3d-stale-tile at filter") != std::string::npos);
  CHECK(html.find("img_filter_3d_linear") != std::string::npos);  // the cause, from the defect table
  CHECK(html.find("pvtc reduce --suite default --case frame-raw-wide") != std::string::npos);
  CHECK(html.find("FAILURE") != std::string::npos);  // without a fails list
  test::TempDir tmp;
  write_reports(tmp.path(), r);
  const SuiteResult back = read_result(tmp / "result.json");
  REQUIRE(back.cases.size() == 1);
  CHECK(back.cases[0].verdict == CaseVerdict::KnownDefect);
  CHECK(back.cases[0].defects == kStaleTile);
  CHECK(back.driver_option == "softpipe");
}

}  // namespace pvtc::conform
