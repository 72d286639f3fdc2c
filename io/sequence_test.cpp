#include <catch2/catch.hpp>

#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/readers.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {
void write_nrrd_u8(const std::filesystem::path& p, Extent3 e, uint8_t value) {
  write_text_and_bytes(p,
                       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + std::to_string(e.x) + " " +
                           std::to_string(e.y) + " " + std::to_string(e.z) + "\nencoding: raw\n\n",
                       std::vector<uint8_t>(e.voxels(), value));
}
}  // namespace

TEST_CASE("natural order compares runs of digits by value") {
  CHECK(natural_less("step2.nrrd", "step10.nrrd"));
  CHECK_FALSE(natural_less("step10.nrrd", "step2.nrrd"));
  CHECK(natural_less("a9", "b1"));
  CHECK(natural_less("s007", "s08"));
  CHECK(natural_less("x", "x1"));
  CHECK_FALSE(natural_less("same", "same"));
}

TEST_CASE("a directory is a sequence in natural order, hidden files skipped") {
  pvtc::test::TempDir dir;
  std::filesystem::create_directory(dir / "seq");
  write_nrrd_u8(dir / "seq/s10.nrrd", {2, 2, 2}, 30);
  write_nrrd_u8(dir / "seq/s2.nrrd", {2, 2, 2}, 20);
  write_nrrd_u8(dir / "seq/s1.nrrd", {2, 2, 2}, 10);
  pvtc::test::write_bytes(dir / "seq/.hidden", {1, 2, 3});
  FloatAnimation a = load_float(dir / "seq");
  REQUIRE(a.step_count() == 3);
  CHECK(a.steps[0][0] == 10.0f);
  CHECK(a.steps[1][0] == 20.0f);
  CHECK(a.steps[2][0] == 30.0f);
}

TEST_CASE("a printf pattern reads consecutive indices from 0 or 1, raw layouts apply per file") {
  pvtc::test::TempDir dir;
  for (int i = 1; i <= 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "step%03d.raw", i);
    pvtc::test::write_bytes(dir / name, bytes_of(std::vector<uint16_t>(8, uint16_t(1000 * i)), true));
  }
  pvtc::test::write_bytes(dir / "step005.raw", std::vector<uint8_t>(16));  // after a gap: not part of it
  LoadOptions o;
  o.raw = RawLayout{{2, 2, 2}, VoxelType::U16, true, 1, {}, 0};
  FloatAnimation a = load_float(dir / "step%03d.raw", o);
  REQUIRE(a.step_count() == 3);
  CHECK(a.steps[2][7] == 3000.0f);
  CHECK_THAT(file_error_of([&] { load_float(dir / "none%d.raw", o); }), Contains("none%d.raw") && Contains("no file"));
}

TEST_CASE("a sequence with one odd-sized file is a FileError naming that file") {
  pvtc::test::TempDir dir;
  write_nrrd_u8(dir / "v0.nrrd", {2, 2, 2}, 1);
  write_nrrd_u8(dir / "v1.nrrd", {2, 2, 2}, 2);
  write_nrrd_u8(dir / "v2.nrrd", {2, 3, 2}, 3);
  std::string msg = file_error_of([&] { load_float(dir / "v%d.nrrd"); });
  CHECK_THAT(msg, Contains("v2.nrrd") && Contains("2x3x2") && Contains("v0.nrrd") && Contains("2x2x2"));
}

TEST_CASE("each file of a sequence must hold one step") {
  pvtc::test::TempDir dir;
  std::filesystem::create_directory(dir / "seq");
  write_text_and_bytes(dir / "seq/a.nrrd", "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 1 1 2\nencoding: raw\n\n",
                       {1, 2});
  CHECK_THAT(file_error_of([&] { load_float(dir / "seq"); }), Contains("a.nrrd") && Contains("2 steps"));
  std::filesystem::create_directory(dir / "empty");
  CHECK_THAT(file_error_of([&] { load_float(dir / "empty"); }), Contains("empty") && Contains("no files"));
}

TEST_CASE("format_pattern formats one integer conversion as printf would and refuses anything else") {
  CHECK(format_pattern("s%03d.raw", 7) == "s007.raw");
  CHECK(format_pattern("s%3d.raw", 7) == "s  7.raw");
  CHECK(format_pattern("s%d.raw", -12) == "s-12.raw");
  CHECK(format_pattern("s%04d", -12) == "s-012");
  CHECK(format_pattern("100%%-%u", 5) == "100%-5");
  for (const char* bad : {"s%s.raw", "s%n", "s%d%d", "none", "s%*d", "s%ld", "s%1234d"})
    CHECK_FALSE(format_pattern(bad, 1).has_value());
}
