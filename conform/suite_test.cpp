#include <catch2/catch.hpp>

#include <filesystem>

#include "conform/report.h"
#include "conform/suite.h"
#include "util/error.h"

namespace pvtc::conform {

TEST_CASE("suite JSON: defaults merge under cases, fields are validated", "[conform][suite]") {
  const Suite s = parse_suite(R"({
    "name": "t", "defaults": {"format": "epvtc", "image": [16, 12], "steps": 4},
    "cases": [
      {"name": "p", "type": "probe", "probe": "s3tc", "samples": 64},
      {"name": "f", "render_steps": [3], "ccc": "thesis", "reference_profile": "ideal", "size": [8, 8, 4]},
      {"name": "g", "format": "raw", "expect": "bounds", "tolerance_lsb": 3}
    ]})", "t.json");
  REQUIRE(s.cases.size() == 3);
  CHECK(s.cases[0].kind == Case::Kind::Probe);
  CHECK(s.cases[0].probe.probe == "s3tc");
  CHECK(s.cases[0].probe.samples == 64);
  const FrameCase& f = s.cases[1].frame;
  CHECK(f.format == Format::EPVTC);
  CHECK(f.width == 16);
  CHECK(f.height == 12);
  CHECK(f.render_steps == std::vector<uint32_t>{3});
  CHECK(f.ccc == CccFormula::Thesis);
  CHECK(f.reference_profile == DecodeProfile::Ideal);
  CHECK(f.size == Extent3{8, 8, 4});
  CHECK(s.cases[2].frame.format == Format::Raw);
  CHECK(s.cases[2].frame.expect == Expectation::Bounds);

  const auto bad = [](const char* text) { return parse_suite(text, "bad.json"); };
  CHECK_THROWS_AS(bad("{"), FileError);
  CHECK_THROWS_AS(bad(R"({"cases": [{"name": "a"}, {"name": "a"}]})"), FileError);
  CHECK_THROWS_AS(bad(R"({"cases": [{"name": "a", "format": "dxt5"}]})"), FileError);
  CHECK_THROWS_AS(bad(R"({"cases": [{"name": "a", "render_steps": [3]}]})"), FileError);  // steps = 3
  CHECK_THROWS_AS(bad(R"({"cases": [{"name": "a", "size": [4, 4]}]})"), FileError);
  CHECK_THROWS_AS(bad(R"({"cases": [{"name": "a", "type": "probe"}]})"), FileError);
  CHECK_THROWS_WITH(bad(R"({"cases": [{"name": "a", "steps": "x"}]})"), Catch::Contains("case 'a'") &&
                                                                          Catch::Contains("\"steps\""));
}

// Found by fuzz/suite_fuzz (fuzz/regressions/suite/): a number that does not fit an integer field was cast
// to it (1e76 into a uint32_t: undefined behaviour; 2^32 + 1: silently 1).
TEST_CASE("integer fields take integers in range only", "[conform][suite]") {
  const auto error_of = [](const std::string& fields) {
    try {
      parse_suite(R"({"cases": [{"name": "a", )" + fields + "}]}", "bad.json");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error_of(R"("size": [24, 2e76, 8])"), Catch::Contains("\"size\"") && Catch::Contains("integer"));
  CHECK_THAT(error_of(R"("steps": 4294967297)"), Catch::Contains("\"steps\": must be an integer in 0..4294967295"));
  CHECK_THAT(error_of(R"("render_steps": [-1])"), Catch::Contains("\"render_steps\""));
  CHECK_THAT(error_of(R"("image": [48.5, 40])"), Catch::Contains("\"image\""));
  CHECK_THAT(error_of(R"("type": "probe", "probe": "s3tc", "samples": 1e10)"), Catch::Contains("\"samples\""));
  CHECK(error_of(R"("steps": 4, "seed": 18446744073709551615)").empty());
}

// Found by fuzz/suite_fuzz (fuzz/regressions/suite/name-not-a-string): nlohmann's type_error escaped.
TEST_CASE("a suite name or description that is not a string is a FileError", "[conform][suite]") {
  CHECK_THROWS_WITH(parse_suite(R"({"name": {}, "cases": []})", "bad.json"),
                    Catch::Contains("bad.json") && Catch::Contains("\"name\" must be a string"));
  CHECK_THROWS_AS(parse_suite(R"({"description": 3, "cases": []})", "bad.json"), FileError);
}

TEST_CASE("the built-in suites parse", "[conform][suite]") {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(default_suite_dir()))
    if (e.path().extension() == ".json") {
      const Suite s = load_suite(e.path());
      CHECK(!s.cases.empty());
      ++n;
    }
  CHECK(n >= 1);
  CHECK(resolve_suite("default", default_suite_dir()).name == "default");
  CHECK_THROWS_AS(resolve_suite("no-such-suite", default_suite_dir()), UsageError);
}

TEST_CASE("case filter globs", "[conform][suite]") {
  CHECK(matches("", "anything"));
  CHECK(matches("*", "x"));
  CHECK(matches("frame-*", "frame-pvtc"));
  CHECK(!matches("frame-*", "probe-s3tc"));
  CHECK(matches("*pvtc*", "frame-epvtc-thesis"));
  CHECK(matches("f?ame", "frame"));
  CHECK(!matches("frame", "frames"));
}

TEST_CASE("report helpers: base64 and XML escaping", "[conform][report]") {
  const auto b64 = [](std::string_view s) {
    return base64({reinterpret_cast<const uint8_t*>(s.data()), s.size()});
  };
  // RFC 4648 §10 test vectors.
  CHECK(b64("") == "");
  CHECK(b64("f") == "Zg==");
  CHECK(b64("fo") == "Zm8=");
  CHECK(b64("foo") == "Zm9v");
  CHECK(b64("foob") == "Zm9vYg==");
  CHECK(b64("fooba") == "Zm9vYmE=");
  CHECK(b64("foobar") == "Zm9vYmFy");
  CHECK(xml_escape("a<b & \"c\">'d'") == "a&lt;b &amp; &quot;c&quot;&gt;&apos;d&apos;");
}

}  // namespace pvtc::conform
