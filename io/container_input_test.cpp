#include <catch2/catch.hpp>

#include <cstdlib>

#include "container/write.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {
// A smooth animation: a ramp that shifts with the step.
Animation ramp(Extent3 e, uint32_t steps) {
  Animation a;
  a.extent = e;
  a.spacing = {1, 1.5, 2};
  a.range = {-3, 9, VoxelType::I16};
  for (uint32_t t = 0; t < steps; ++t) {
    a.steps.emplace_back(e.voxels());
    for (uint32_t k = 0; k < e.z; ++k)
      for (uint32_t j = 0; j < e.y; ++j)
        for (uint32_t i = 0; i < e.x; ++i) a.steps[t][e.index(i, j, k)] = uint8_t(20 + 8 * i + 5 * j + 3 * k + 10 * t);
  }
  return a;
}
}  // namespace

TEST_CASE("a raw container imports to exactly its steps, range and spacing") {
  pvtc::test::TempDir dir;
  Animation a = ramp({6, 5, 3}, 5);
  EncodeOptions raw;
  raw.format = Format::Raw;
  write_animation(dir / "a.pvtc", a, raw, Stage1::Lzo1x1);
  Animation b = load_animation(dir / "a.pvtc");
  CHECK(b.extent == a.extent);
  CHECK(b.spacing == a.spacing);
  CHECK(b.range == a.range);
  CHECK(b.steps == a.steps);
  // load_float maps the codes back to the original units.
  FloatAnimation f = load_float(dir / "a.pvtc");
  CHECK(f.source_type == VoxelType::I16);
  CHECK(f.steps[1][0] == Approx(a.range.to_original(a.steps[1][0])));
}

TEST_CASE("a PVTC container imports its real steps only, close to the originals") {
  pvtc::test::TempDir dir;
  Animation a = ramp({8, 8, 2}, 4);  // two groups, the second padded with a repeat of step 3
  EncodeOptions pvtc_options;
  pvtc_options.format = Format::PVTC;
  write_animation(dir / "p.pvtc", a, pvtc_options, Stage1::None);
  Animation b = load_animation(dir / "p.pvtc");
  REQUIRE(b.step_count() == 4);
  int worst = 0;
  for (uint32_t t = 0; t < 4; ++t)
    for (size_t i = 0; i < a.steps[t].size(); ++i)
      worst = std::max(worst, std::abs(int(a.steps[t][i]) - b.steps[t][i]));
  CHECK(worst <= 12);
}

TEST_CASE("a damaged container is a FileError naming it") {
  pvtc::test::TempDir dir;
  Animation a = ramp({6, 5, 3}, 2);
  EncodeOptions raw;
  raw.format = Format::Raw;
  write_animation(dir / "d.pvtc", a, raw, Stage1::None);
  auto bytes = pvtc::test::read_bytes(dir / "d.pvtc");
  bytes[bytes.size() - 5] ^= 0x40;  // inside the last group's payload
  pvtc::test::write_bytes(dir / "d.pvtc", bytes);
  CHECK_THAT(file_error_of([&] { load_animation(dir / "d.pvtc"); }), Contains("d.pvtc"));
}
