#include "container/part.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;
using Catch::Matchers::Contains;

namespace {

Animation animation(uint32_t steps) {
  Animation a;
  a.extent = {13, 9, 6};
  a.range = {-2, 7, VoxelType::F32};
  for (uint32_t t = 0; t < steps; ++t) {
    a.steps.emplace_back(a.extent.voxels());
    for (size_t i = 0; i < a.steps[t].size(); ++i)
      a.steps[t][i] = uint8_t(128 + 100 * std::sin(double(i) * 0.05 + t * 0.7));
  }
  return a;
}

StepSource source_of(const Animation& a) {
  return {a.extent, a.spacing, a.range, a.step_count(), [&a](uint32_t t) { return a.steps.at(t); }};
}

// Parts 1..n of `a` written to dir/NAME-K.part; their paths.
std::vector<std::filesystem::path> write_parts(const std::filesystem::path& dir, const std::string& name,
                                               const Animation& a, const EncodeOptions& opt, uint32_t n,
                                               const std::string& id = "v.nrrd, 100 bytes in 1 file") {
  std::vector<std::filesystem::path> out;
  for (uint32_t k = 1; k <= n; ++k) {
    out.push_back(dir / (name + "-" + std::to_string(k) + ".part"));
    write_part(out.back(), source_of(a), opt, Stage1::Lzo1x1, {k, n}, id);
  }
  return out;
}

}  // namespace

TEST_CASE("parts merged in any order are byte-identical to one encode, for any part count") {
  pvtc::test::TempDir dir;
  const uint32_t steps = GENERATE(1u, 7u, 12u);
  const Animation a = animation(steps);
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    EncodeOptions opt;
    opt.format = f;
    write_stream(dir / "one.pvtc", source_of(a), opt, Stage1::Lzo1x1);
    const std::vector<uint8_t> one = pvtc::test::read_bytes(dir / "one.pvtc");
    for (uint32_t n : {1u, 2u, 3u, 9u}) {  // 9: more parts than PVTC groups, some parts empty
      INFO(to_string(f) << ", " << steps << " steps, " << n << " parts");
      std::vector<std::filesystem::path> parts = write_parts(dir.path(), "p", a, opt, n);
      std::reverse(parts.begin(), parts.end());
      merge_parts(parts, dir / "merged.pvtc");
      CHECK(pvtc::test::read_bytes(dir / "merged.pvtc") == one);
    }
  }
}

TEST_CASE("part_groups splits the groups evenly and in order; parse_part takes K/N only") {
  uint32_t next = 0;
  for (uint32_t k = 1; k <= 4; ++k) {
    const auto [first, end] = part_groups(10, {k, 4});
    CHECK(first == next);
    CHECK(end - first >= 2);
    CHECK(end - first <= 3);
    next = end;
  }
  CHECK(next == 10);
  CHECK(parse_part("2/8") == PartSpec{2, 8});
  CHECK(parse_part("1/1") == PartSpec{1, 1});
  for (const char* bad : {"0/4", "5/4", "2", "/4", "2/", "a/4", "2/4x", "-1/4", ""}) CHECK_FALSE(parse_part(bad));
}

TEST_CASE("merge refuses a missing, duplicate, foreign or damaged part, naming it, and writes nothing") {
  pvtc::test::TempDir dir;
  const Animation a = animation(12);
  EncodeOptions opt;
  opt.format = Format::PVTC;
  const std::vector<std::filesystem::path> parts = write_parts(dir.path(), "p", a, opt, 3);
  const std::filesystem::path out = dir / "out.pvtc";

  CHECK_THROWS_WITH(merge_parts({parts[0], parts[2]}, out), Contains("part 2 of 3 is missing"));
  CHECK_THROWS_WITH(merge_parts({parts[0], parts[1], parts[1], parts[2]}, out), Contains("are both part 2 of 3"));

  const auto other_input = write_parts(dir.path(), "q", a, opt, 3, "w.nrrd, 100 bytes in 1 file");
  CHECK_THROWS_WITH(merge_parts({parts[0], other_input[1], parts[2]}, out),
                    Contains(other_input[1].string()) && Contains("another input"));
  EncodeOptions epvtc = opt;
  epvtc.format = Format::EPVTC;
  const auto other_format = write_parts(dir.path(), "r", a, epvtc, 3);
  CHECK_THROWS_WITH(merge_parts({parts[0], other_format[1], parts[2]}, out), Contains("other settings"));
  const auto other_count = write_parts(dir.path(), "s", a, opt, 4);
  CHECK_THROWS_WITH(merge_parts({parts[0], parts[1], other_count[2]}, out), Contains("part 3 of 4"));

  // A flipped byte in a group's stored bytes, a truncated file, something else entirely.
  std::vector<uint8_t> bytes = pvtc::test::read_bytes(parts[1]);
  std::vector<uint8_t> flipped = bytes;
  flipped[flipped.size() - 20] ^= 0x40;
  pvtc::test::write_bytes(dir / "flipped.part", flipped);
  CHECK_THROWS_AS(merge_parts({parts[0], dir / "flipped.part", parts[2]}, out), FileError);
  CHECK_THROWS_WITH(merge_parts({parts[0], dir / "flipped.part", parts[2]}, out), Contains("damaged"));
  pvtc::test::write_bytes(dir / "short.part", std::vector<uint8_t>(bytes.begin(), bytes.end() - 9));
  CHECK_THROWS_WITH(merge_parts({parts[0], dir / "short.part", parts[2]}, out), Contains("not a whole part file"));
  CHECK_THROWS_WITH(read_part_info(dir / "out.pvtc"), Contains("cannot read"));
  write_stream(dir / "c.pvtc", source_of(a), opt, Stage1::None);
  CHECK_THROWS_WITH(read_part_info(dir / "c.pvtc"), Contains("is not a part file"));
  CHECK_FALSE(std::filesystem::exists(out));
}
