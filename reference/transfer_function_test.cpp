#include "reference/transfer_function.h"

#include <algorithm>

#include <catch2/catch.hpp>

#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc::reference;

namespace {
const char* kRamp = R"({"name": "ramp", "points": [
  {"value": 0, "color": [0, 0, 0], "alpha": 0}, {"value": 255, "color": [1, 1, 1], "alpha": 1}]})";

std::string error_of(const std::string& text) {
  try {
    parse_transfer_function(text, "t.json");
  } catch (const pvtc::FileError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a two-point ramp tabulates to the identity", "[tf]") {
  const TransferFunction tf = parse_transfer_function(kRamp, "ramp.json");
  CHECK(tf.name == "ramp");
  const TransferTable t = tabulate(tf);
  for (int i = 0; i < 256; ++i) CHECK(t[i] == Texel{uint8_t(i), uint8_t(i), uint8_t(i), uint8_t(i)});
}

TEST_CASE("constant outside the control points, linear between, steps at equal values", "[tf]") {
  const TransferFunction tf = parse_transfer_function(R"({"points": [
    {"value": 100, "color": [1, 0, 0], "alpha": 0.2},
    {"value": 150, "color": [0, 0, 1], "alpha": 0.6},
    {"value": 150, "color": [0, 1, 0], "alpha": 1}]})",
                                                      "step.json");
  CHECK(tf.name == "step");  // from the file name
  const TransferTable t = tabulate(tf);
  CHECK(t[0] == Texel{255, 0, 0, 51});
  CHECK(t[100] == Texel{255, 0, 0, 51});
  CHECK(t[125] == Texel{128, 0, 128, 102});  // half-way: 127.5 rounds up, alpha 0.4·255 = 102
  CHECK(t[150] == Texel{0, 255, 0, 255});
  CHECK(t[255] == Texel{0, 255, 0, 255});
}

TEST_CASE("bad transfer functions give errors naming the file and the field", "[tf]") {
  CHECK_THAT(error_of("{"), Catch::Contains("t.json") && Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of("[]"), Catch::Contains("points"));
  CHECK_THAT(error_of(R"({"points": []})"), Catch::Contains("non-empty"));
  CHECK_THAT(error_of(R"({"points": [{"value": 300, "color": [0,0,0], "alpha": 0}]})"),
             Catch::Contains("points[0].value"));
  CHECK_THAT(error_of(R"({"points": [{"value": 3, "color": [0,0], "alpha": 0}]})"), Catch::Contains("points[0].color"));
  CHECK_THAT(error_of(R"({"points": [{"value": 3, "color": [0,0,0]}]})"), Catch::Contains("missing \"alpha\""));
  CHECK_THAT(error_of(R"({"points": [{"value": 9, "color": [0,0,0], "alpha": 0},
                                    {"value": 8, "color": [0,0,0], "alpha": 2}]})"),
             Catch::Contains("points[1]"));
}

// Found by fuzz/transfer_function_fuzz (fuzz/regressions/transfer_function/): nlohmann reports a number
// beyond double's range as out_of_range, not parse_error, and it escaped the reader.
TEST_CASE("a number too large for a double is a FileError, not another exception", "[tf]") {
  CHECK_THAT(error_of(R"({"points": [{"value": 1e999, "color": [0,0,0], "alpha": 0}]})"),
             Catch::Contains("t.json") && Catch::Contains("not valid JSON") && Catch::Contains("number overflow"));
}

TEST_CASE("presets: vorticity, ct and fire parse and are transparent at 0", "[tf]") {
  const auto names = transfer_preset_names();
  for (const char* n : {"ct", "fire", "vorticity"}) CHECK(std::find(names.begin(), names.end(), n) != names.end());
  for (const auto& n : names) {
    const TransferFunction tf = transfer_preset(n);
    CHECK(tf.name == n);
    CHECK(tabulate(tf)[0][3] == 0);
  }
  CHECK_THROWS_AS(transfer_preset("nope"), pvtc::UsageError);
}

TEST_CASE("a transfer function from a file; a missing file is an error", "[tf]") {
  pvtc::test::TempDir dir;
  const std::string text = kRamp;
  pvtc::test::write_bytes(dir / "mine.json", std::vector<uint8_t>(text.begin(), text.end()));
  CHECK(resolve_transfer_function((dir / "mine.json").string()).points.size() == 2);
  CHECK(resolve_transfer_function("fire").name == "fire");
  CHECK_THROWS_AS(resolve_transfer_function((dir / "absent.json").string()), pvtc::UsageError);
  CHECK_THROWS_AS(load_transfer_function(dir / "absent.json"), pvtc::FileError);
}
