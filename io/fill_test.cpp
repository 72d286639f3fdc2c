#include <catch2/catch.hpp>
#include <cmath>

#include "io/fill.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

TEST_CASE("fill policies parse (--fill)") {
  CHECK(parse_fill("error") == FillPolicy{FillMode::Error});
  CHECK(parse_fill("min") == FillPolicy{FillMode::Min});
  CHECK(parse_fill("max") == FillPolicy{FillMode::Max});
  CHECK(parse_fill("zero") == FillPolicy{FillMode::Zero});
  CHECK(parse_fill("-2.5") == FillPolicy{FillMode::Value, -2.5});
  for (const char* bad : {"", "nan", "inf", "mean", "1x", "minimum"}) CHECK_FALSE(parse_fill(bad));
  CHECK(to_string(FillPolicy{FillMode::Value, 7}) == "7");
}

namespace {

// Float raw voxels 10, NaN, 20, +Inf, 30, -Inf over two steps of 3.
LoadOptions raw_options(FillPolicy p) {
  LoadOptions o;
  o.raw = RawLayout{{3, 1, 1}, VoxelType::F32, false, 2, {}, 0};
  o.fill = p;
  return o;
}

std::filesystem::path write_holes(const pvtc::test::TempDir& dir) {
  pvtc::test::write_bytes(dir / "holes.raw", bytes_of(std::vector<float>{10, NAN, 20, INFINITY, 30, -INFINITY}));
  return dir / "holes.raw";
}

}  // namespace

TEST_CASE("fill voxels are left out of the range and take the policy's value") {
  pvtc::test::TempDir dir;
  auto p = write_holes(dir);
  // The valid range is 10..30 whatever the policy; code = round((v - 10) * 255 / 20).
  struct Case {
    FillPolicy policy;
    float value;   // what load_float gives a fill voxel
    uint8_t code;  // what load_animation gives it
  } cases[] = {{{FillMode::Min}, 10, 0},
               {{FillMode::Max}, 30, 255},
               {{FillMode::Zero}, 0, 0},         // 0 is below the range: clamped to code 0
               {{FillMode::Value, 15}, 15, 64},  // round(63.75)
               {{FillMode::Value, 1e6}, 1e6f, 255}};
  for (const auto& c : cases) {
    LoadReport report;
    Animation a = load_animation(p, raw_options(c.policy), &report);
    CHECK(a.range.min == 10);
    CHECK(a.range.max == 30);
    CHECK(a.steps[0] == std::vector<uint8_t>{0, c.code, 128});
    CHECK(a.steps[1] == std::vector<uint8_t>{c.code, 255, c.code});
    CHECK(report.fill.count.non_finite == 3);
    CHECK(report.fill.count.file_fill == 0);
    FloatAnimation f = load_float(p, raw_options(c.policy), &report);
    CHECK(f.steps[0] == std::vector<float>{10, c.value, 20});
    CHECK(f.steps[1] == std::vector<float>{c.value, 30, c.value});
    CHECK(report.fill.count.total() == 3);
  }
}

TEST_CASE("fill policy error refuses NaN and infinities, naming the file, the count and the option") {
  pvtc::test::TempDir dir;
  auto p = write_holes(dir);
  for (bool as_float : {false, true})
    CHECK_THAT(file_error_of([&] {
                 if (as_float)
                   load_float(p, raw_options({FillMode::Error}));
                 else
                   load_animation(p, raw_options({FillMode::Error}));
               }),
               Contains("holes.raw") && Contains("3 NaN or infinite") && Contains("--fill"));
}

TEST_CASE("an input that is all fill is constant at the fill value") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "all.raw", bytes_of(std::vector<float>{NAN, NAN}));
  LoadOptions o;
  o.raw = RawLayout{{2, 1, 1}, VoxelType::F32, false, 1, {}, 0};
  o.fill = {FillMode::Value, 4};
  LoadReport report;
  Animation a = load_animation(dir / "all.raw", o, &report);
  CHECK(a.range.min == 4);
  CHECK(a.range.max == 4);
  CHECK(a.steps[0] == std::vector<uint8_t>{0, 0});
  CHECK(report.fill.count.non_finite == 2);
}

TEST_CASE("a clean input reports no fill voxels and normalises as before") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "c.raw", bytes_of(std::vector<float>{-1, 1}));
  LoadOptions o;
  o.raw = RawLayout{{2, 1, 1}, VoxelType::F32, false, 1, {}, 0};
  o.fill = {FillMode::Error};
  LoadReport report;
  Animation a = load_animation(dir / "c.raw", o, &report);
  CHECK(a.steps[0] == std::vector<uint8_t>{0, 255});
  CHECK(report.fill.count.total() == 0);
  CHECK(describe_fill(report.fill, o.fill) == "0 fill voxels (0 NaN/Inf, 0 file fill values) set to error (0)");
}
