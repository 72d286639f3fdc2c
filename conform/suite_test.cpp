#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <set>

#include "conform/report.h"
#include "conform/suite.h"
#include "reference/renderer.h"
#include "util/error.h"

namespace pvtc::conform {

TEST_CASE("suite JSON: defaults merge under cases, fields are validated", "[conform][suite]") {
  const Suite s = parse_suite(R"({
    "name": "t", "defaults": {"format": "epvtc", "image": [16, 12], "steps": 4},
    "cases": [
      {"name": "p", "type": "probe", "probe": "s3tc", "samples": 64},
      {"name": "f", "render_steps": [3], "ccc": "thesis", "reference_profile": "ideal", "size": [8, 8, 4]},
      {"name": "g", "format": "raw", "expect": "bounds", "tolerance_lsb": 3}
    ]})",
                              "t.json");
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
  CHECK_THROWS_WITH(bad(R"({"cases": [{"name": "a", "steps": "x"}]})"),
                    Catch::Contains("case 'a'") && Catch::Contains("\"steps\""));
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

TEST_CASE("a matrix expands by cartesian product into named cases", "[conform][suite][matrix]") {
  const Suite s = parse_suite(R"({
    "defaults": {"steps": 4},
    "cases": [{"name": "probe-s3tc", "type": "probe", "probe": "s3tc"}],
    "axes": {"fmt": [{"name": "raw", "format": "raw", "description": "R8"},
                     {"name": "epvtc-thesis", "format": "epvtc", "ccc": "thesis"}]},
    "matrix": [{"name": "frame", "description": "m", "base": {"render_steps": [3]},
                "axes": ["fmt",
                         [{"name": "jet-21x18x7", "dataset": "jet", "size": [21, 18, 7]}, {"name": "", "seed": 2}],
                         [{"name": "oblique", "rotate": [20, 35, 10], "description": "o"},
                          {"name": "64x48", "image": [64, 48], "models": ["llvmpipe"]}]],
                "exclude": [{"format": "raw", "image": [64, 48], "reason": "why not"},
                            {"match": "*epvtc*/oblique", "dataset": "jet", "reason": "glob"}]}]})",
                              "m.json");
  std::vector<std::string> names;
  for (const Case& c : s.cases) names.push_back(c.name);
  // The first axis varies slowest; an empty fragment adds nothing to the name.
  CHECK(names == std::vector<std::string>{"probe-s3tc", "frame-raw/jet-21x18x7/oblique", "frame-raw/oblique",
                                          "frame-epvtc-thesis/jet-21x18x7/64x48", "frame-epvtc-thesis/oblique",
                                          "frame-epvtc-thesis/64x48"});
  REQUIRE(s.excluded.size() == 3);
  CHECK(s.excluded[0].name == "frame-raw/jet-21x18x7/64x48");
  CHECK(s.excluded[0].reason == "why not");
  CHECK(s.excluded[1].name == "frame-raw/64x48");
  CHECK(s.excluded[2].name == "frame-epvtc-thesis/jet-21x18x7/oblique");
  CHECK(s.excluded[2].reason == "glob");
  const FrameCase& f = s.cases[3].frame;
  CHECK(f.format == Format::EPVTC);
  CHECK(f.ccc == CccFormula::Thesis);
  CHECK(f.dataset == "jet");
  CHECK(f.size == Extent3{21, 18, 7});
  CHECK(f.width == 64);
  CHECK(f.render_steps == std::vector<uint32_t>{3});  // base
  CHECK(f.steps == 4);                                // defaults
  CHECK(s.cases[3].models == std::vector<std::string>{"llvmpipe"});
  CHECK(runs_under(s.cases[3], "llvmpipe"));
  CHECK(!runs_under(s.cases[3], "softpipe"));
  CHECK(runs_under(s.cases[1], "softpipe"));
  CHECK(s.cases[1].description == "R8; o");
  CHECK(s.cases[3].description == "m");  // no entry describes itself: the matrix's
  CHECK(s.cases[4].description == "o");
  CHECK(s.cases[5].description == "m");
}

TEST_CASE("matrix errors name the matrix and the field", "[conform][suite][matrix]") {
  const auto error_of = [](const std::string& matrix) {
    try {
      parse_suite(R"({"axes": {"a": [{"name": "x", "image": [8, 8]}]}, "matrix": [)" + matrix + "]}", "bad.json");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error_of(R"({"axes": ["a"]})"), Catch::Contains("matrix 0") && Catch::Contains("\"name\""));
  CHECK_THAT(error_of(R"({"name": "m", "axes": []})"), Catch::Contains("matrix 'm'") && Catch::Contains("\"axes\""));
  CHECK_THAT(error_of(R"({"name": "m", "axes": ["b"]})"), Catch::Contains("axis 'b' is not in"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": [[{"format": "raw"}]]})"), Catch::Contains("axis 0 entry 0"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": [[{"name": "a/b"}]]})"), Catch::Contains("a/b"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": [[{"name": "x"}, {"name": "x"}]]})"), Catch::Contains("appears twice"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": ["a", [{"name": "y", "image": [4, 4]}]]})"),
             Catch::Contains("matrix 'm'") && Catch::Contains("\"image\"") && Catch::Contains("one axis per field"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": [[{"name": "y", "format": "dxt5"}]]})"),
             Catch::Contains("case 'm-y' (matrix 'm')") && Catch::Contains("\"format\""));
  CHECK_THAT(error_of(R"({"name": "m", "axes": [[{"name": "y", "models": ["nosuch"]}]]})"),
             Catch::Contains("\"models\"") && Catch::Contains("nosuch"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": ["a"], "exclude": [{"image": [8, 8]}]})"),
             Catch::Contains("matrix 'm'") && Catch::Contains("\"exclude\"") && Catch::Contains("reason"));
  CHECK_THAT(error_of(R"({"name": "m", "axes": ["a"], "cases": []})"),
             Catch::Contains("\"cases\": not a matrix field"));
  // Two matrices may not name the same case.
  CHECK_THAT(error_of(R"({"name": "m", "axes": ["a"]}, {"name": "m", "axes": ["a"]})"),
             Catch::Contains("'m-x' appears twice"));
  // 10^6 combinations: refused before expanding.
  std::string ten = "[";
  for (int i = 0; i < 10; ++i) ten += std::string(i ? ", " : "") + R"({"name": "e)" + std::to_string(i) + R"("})";
  ten += "]";
  const std::string six = ten + "," + ten + "," + ten + "," + ten + "," + ten + "," + ten;
  CHECK_THAT(error_of(R"({"name": "m", "axes": [)" + six + "]}"), Catch::Contains("more than 100000 cases"));
  CHECK(error_of(R"({"name": "m", "axes": ["a"]})").empty());
}

TEST_CASE("the full suite: names unique and stable, every dimension covered", "[conform][suite][matrix]") {
  const Suite s = resolve_suite("full", default_suite_dir());
  std::set<std::string> names;
  size_t frames = 0, probes = 0;
  for (const Case& c : s.cases) {
    CHECK(names.insert(c.name).second);
    (c.kind == Case::Kind::Frame ? frames : probes) += 1;
  }
  for (const ExcludedCase& x : s.excluded) CHECK(names.insert(x.name).second);
  CHECK(frames >= 200);
  CHECK(probes == 9);  // every probe of gpu/probe_rows.h
  // Every 2D ASTC footprint has a frame case.
  for (const Footprint& fp :
       {Footprint{4, 4, 1}, Footprint{5, 4, 1}, Footprint{5, 5, 1}, Footprint{6, 5, 1}, Footprint{6, 6, 1},
        Footprint{8, 5, 1}, Footprint{8, 6, 1}, Footprint{8, 8, 1}, Footprint{10, 5, 1}, Footprint{10, 6, 1},
        Footprint{10, 8, 1}, Footprint{10, 10, 1}, Footprint{12, 10, 1}, Footprint{12, 12, 1}}) {
    size_t n = 0;
    for (const Case& c : s.cases)
      n += c.kind == Case::Kind::Frame && is_astc(c.frame.format) && format_info(c.frame.format).block == fp;
    CHECK(n >= 1);
  }
  // Names are the stable interface of a farm (shards, JUnit history): a few spelled out.
  for (const char* n : {"frame-data-epvtc-thesis-float/jet-21x18x7", "frame-view-raw/y180",
                        "frame-viewport-pvtc/1024x1024", "frame-slices-epvtc/s66-twice-diagonal/oblique",
                        "frame-steps-pvtc/vortex-t4-last", "frame-real-epvtc/vortex-128x128x128"})
    CHECK(names.count(n) == 1);
  // Parsing twice gives the same cases in the same order.
  const Suite again = resolve_suite("full", default_suite_dir());
  REQUIRE(again.cases.size() == s.cases.size());
  for (size_t i = 0; i < s.cases.size(); ++i) CHECK(again.cases[i].name == s.cases[i].name);
  // The hard-step transfer function is found beside the suite file.
  bool step = false;
  for (const Case& c : s.cases) step = step || c.frame.tf.ends_with("tf/hard-step.json");
  CHECK(step);
  // Frames that softpipe's float tiles cannot hold are not for softpipe.
  for (const Case& c : s.cases)
    if (c.kind == Case::Kind::Frame && !reference::float_tiles_resident(c.frame.width, c.frame.height))
      CHECK(!runs_under(c, "softpipe"));
}

TEST_CASE("shards: every case in exactly one, whatever the order", "[conform][suite][shard]") {
  const Suite s = resolve_suite("full", default_suite_dir());
  for (uint32_t n : {1u, 2u, 3u, 4u, 7u, 64u}) {
    std::map<std::string, int> seen;
    std::vector<size_t> sizes(n, 0);
    for (uint32_t k = 1; k <= n; ++k)
      for (const Case& c : s.cases)
        if (in_shard(Shard{k, n}, c.name)) ++seen[c.name], ++sizes[k - 1];
    CHECK(seen.size() == s.cases.size());
    for (const auto& [name, times] : seen) CHECK(times == 1);
    // Roughly balanced by count (a hash, not a scheduler).
    if (n <= 4)
      for (size_t z : sizes) CHECK(z > s.cases.size() / n / 2);
  }
  // Membership depends on the name alone: a suite with its cases in the other order, or with cases added,
  // has the same cases in each shard.
  std::string forward, backward;
  for (int i = 0; i < 40; ++i) {
    const std::string c = R"({"name": "c)" + std::to_string(i) + R"(", "type": "probe", "probe": "s3tc"})";
    forward += (forward.empty() ? "" : ", ") + c;
    backward = c + (backward.empty() ? "" : ", ") + backward;
  }
  const auto shard_of = [](const std::string& cases, Shard sh) {
    std::set<std::string> out;
    for (const Case& c : parse_suite("{\"cases\": [" + cases + "]}", "s.json").cases)
      if (in_shard(sh, c.name)) out.insert(c.name);
    return out;
  };
  for (uint32_t k = 1; k <= 3; ++k) {
    CHECK(shard_of(forward, {k, 3}) == shard_of(backward, {k, 3}));
    std::set<std::string> more = shard_of(forward + R"(, {"name": "new", "type": "probe", "probe": "s3tc"})", {k, 3});
    more.erase("new");
    CHECK(more == shard_of(forward, {k, 3}));
  }
  CHECK(parse_shard("2/4").index == 2);
  CHECK(parse_shard("2/4").count == 4);
  CHECK(parse_shard("1/1").to_string() == "1/1");
  for (const char* bad : {"", "1", "0/4", "5/4", "1/0", "a/4", "1/4/2", "-1/4", "1/ 4", "99999999999/1"})
    CHECK_THROWS_AS(parse_shard(bad), UsageError);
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
  const auto b64 = [](std::string_view s) { return base64({reinterpret_cast<const uint8_t*>(s.data()), s.size()}); };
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
