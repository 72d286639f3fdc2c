#include <catch2/catch.hpp>

#include "io/fixtures_test.h"
#include "io/load.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

TEST_CASE("load_animation normalises wider input over the whole animation, keeping the range") {
  pvtc::test::TempDir dir;
  // Two steps of int16: the minimum is in step 0, the maximum in step 1.
  std::vector<int16_t> v = {-100, 0, 50, 100, 200, 300, 150, -50};
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(v));
  LoadOptions o;
  o.raw = RawLayout{{2, 2, 1}, VoxelType::I16, false, 2, {}, 0};
  Animation a = load_animation(dir / "v.raw", o);
  REQUIRE(a.step_count() == 2);
  CHECK(a.range.min == -100);
  CHECK(a.range.max == 300);
  CHECK(a.range.source_type == VoxelType::I16);
  // code = round((v + 100) * 255 / 400)
  CHECK(a.steps[0] == std::vector<uint8_t>{0, 64, 96, 128});
  CHECK(a.steps[1] == std::vector<uint8_t>{191, 255, 159, 32});
}

TEST_CASE("load_animation keeps 8-bit input as it is") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "v.raw", {10, 20, 30, 40});
  LoadOptions o;
  o.raw = RawLayout{{2, 2, 1}, VoxelType::U8, false, 1, {}, 0};
  Animation a = load_animation(dir / "v.raw", o);
  CHECK(a.steps[0] == std::vector<uint8_t>{10, 20, 30, 40});
  CHECK(a.range == ValueRange{0, 255, VoxelType::U8});
}

TEST_CASE("NaN in the data becomes the minimum by default, and is an error with --fill error") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "n.raw", bytes_of(std::vector<float>{1, NAN, 3}));
  LoadOptions o;
  o.raw = RawLayout{{3, 1, 1}, VoxelType::F32, false, 1, {}, 0};
  CHECK(load_animation(dir / "n.raw", o).steps[0] == std::vector<uint8_t>{0, 0, 255});
  o.fill = {FillMode::Error};
  CHECK_THAT(file_error_of([&] { load_animation(dir / "n.raw", o); }), Contains("n.raw") && Contains("NaN"));
}

TEST_CASE("unrecognised and missing inputs are FileErrors naming them") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "mystery.bin", {1, 2, 3, 4, 5});
  CHECK_THAT(file_error_of([&] { load_animation(dir / "mystery.bin"); }),
             Contains("mystery.bin") && Contains("not a recognised format"));
  CHECK_THAT(file_error_of([&] { load_animation(dir / "missing.nrrd"); }),
             Contains("missing.nrrd") && Contains("no such file"));
  CHECK_THAT(file_error_of([&] { load_animation(dir / "missing.nii.gz"); }), Contains("missing.nii.gz"));
}
