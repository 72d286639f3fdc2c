#include <catch2/catch.hpp>

#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/voxel_convert.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {
LoadOptions raw(Extent3 e, VoxelType t, bool big, uint32_t steps = 1, uint64_t header = 0) {
  LoadOptions o;
  o.raw = RawLayout{e, t, big, steps, Spacing3{1, 2, 3}, header};
  return o;
}
}  // namespace

TEST_CASE("the test fixtures assume a little-endian host") { REQUIRE(host_is_little_endian()); }

TEST_CASE("raw uint8 with two steps and a skipped header") {
  pvtc::test::TempDir dir;
  std::vector<uint8_t> bytes = {9, 9, 9};  // header to skip
  for (int i = 0; i < 16; ++i) bytes.push_back(uint8_t(i * 10));
  pvtc::test::write_bytes(dir / "v.raw", bytes);
  FloatAnimation a = load_float(dir / "v.raw", raw({2, 2, 2}, VoxelType::U8, false, 2, 3));
  REQUIRE(a.step_count() == 2);
  CHECK(a.extent == Extent3{2, 2, 2});
  CHECK(a.spacing == Spacing3{1, 2, 3});
  CHECK(a.source_type == VoxelType::U8);
  CHECK(a.steps[0][7] == 70.0f);
  CHECK(a.steps[1][0] == 80.0f);
  CHECK(a.steps[1][7] == 150.0f);
}

TEST_CASE("raw int16, uint16, float32 and float64 in both byte orders") {
  pvtc::test::TempDir dir;
  for (bool big : {false, true}) {
    std::vector<int16_t> i16 = {-32768, -1, 0, 1, 300, 32767};
    pvtc::test::write_bytes(dir / "i16.raw", bytes_of(i16, big));
    auto a = load_float(dir / "i16.raw", raw({3, 2, 1}, VoxelType::I16, big));
    for (size_t i = 0; i < i16.size(); ++i) CHECK(a.steps[0][i] == float(i16[i]));

    std::vector<uint16_t> u16 = {0, 1, 255, 256, 40000, 65535};
    pvtc::test::write_bytes(dir / "u16.raw", bytes_of(u16, big));
    a = load_float(dir / "u16.raw", raw({1, 3, 2}, VoxelType::U16, big));
    for (size_t i = 0; i < u16.size(); ++i) CHECK(a.steps[0][i] == float(u16[i]));

    std::vector<float> f32 = {-1.5f, 0.0f, 3.25e-7f, 1e30f, -0.0f, 42.0f};
    pvtc::test::write_bytes(dir / "f32.raw", bytes_of(f32, big));
    a = load_float(dir / "f32.raw", raw({2, 3, 1}, VoxelType::F32, big));
    for (size_t i = 0; i < f32.size(); ++i) CHECK(a.steps[0][i] == f32[i]);

    std::vector<double> f64 = {-2.5, 0.125, 1e10, 7, -8, 1.0 / 3};
    pvtc::test::write_bytes(dir / "f64.raw", bytes_of(f64, big));
    a = load_float(dir / "f64.raw", raw({1, 1, 6}, VoxelType::F64, big));
    for (size_t i = 0; i < f64.size(); ++i) CHECK(a.steps[0][i] == float(f64[i]));
    CHECK(a.source_type == VoxelType::F64);
  }
}

TEST_CASE("a raw file whose length does not match its layout is a FileError naming both sizes") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "short.raw", std::vector<uint8_t>(2 * 4 * 4 * 4 - 1));
  std::string msg = file_error_of([&] { load_float(dir / "short.raw", raw({4, 4, 4}, VoxelType::I16, false)); });
  CHECK_THAT(msg, Contains("short.raw") && Contains("needs 128 bytes") && Contains("holds 127"));

  pvtc::test::write_bytes(dir / "long.raw", std::vector<uint8_t>(65));
  msg = file_error_of([&] { load_float(dir / "long.raw", raw({4, 4, 4}, VoxelType::U8, false)); });
  CHECK_THAT(msg, Contains("long.raw") && Contains("needs 64 bytes") && Contains("holds 65"));
}

TEST_CASE("a raw layout too large to compute is rejected before anything is read") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "x.raw", std::vector<uint8_t>(8));
  std::string msg = file_error_of([&] {
    load_float(dir / "x.raw", raw({4000000000u, 4000000000u, 4000000000u}, VoxelType::F64, false, 1000));
  });
  CHECK_THAT(msg, Contains("x.raw") && Contains("too large"));
}

TEST_CASE("a missing raw file is a FileError naming it") {
  pvtc::test::TempDir dir;
  std::string msg = file_error_of([&] { load_float(dir / "absent.raw", raw({1, 1, 1}, VoxelType::U8, false)); });
  CHECK_THAT(msg, Contains("absent.raw") && Contains("no such file"));
}

TEST_CASE("a .raw file without a layout asks for one") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "v.raw", std::vector<uint8_t>(8));
  CHECK_THROWS_AS(load_float(dir / "v.raw"), UsageError);
}

TEST_CASE("a raw layout of more steps than kMaxLoadSteps is rejected") {
  pvtc::test::TempDir dir;
  const uint32_t over = kMaxLoadSteps + 1;
  pvtc::test::write_bytes(dir / "many.raw", std::vector<uint8_t>(over));
  std::string msg = file_error_of([&] { load_float(dir / "many.raw", raw({1, 1, 1}, VoxelType::U8, false, over)); });
  CHECK_THAT(msg, Contains("many.raw") && Contains(std::to_string(over) + " time steps"));
}
