#include "io/animation_stream.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>

#include "container/write.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/step_reader.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {

// Float voxels of `steps` steps, with NaN every `nan_every` voxels (0: none); values differ per step so the
// range spans steps.
std::vector<float> float_data(Extent3 e, uint32_t steps, uint64_t nan_every = 0) {
  std::vector<float> v(e.voxels() * steps);
  for (uint64_t i = 0; i < v.size(); ++i) {
    v[i] = float(std::sin(double(i) * 0.001) * 40.0 + double(i / e.voxels()) * 3.0);
    if (nan_every && i % nan_every == 7) v[i] = NAN;
  }
  return v;
}

std::string nrrd_header(Extent3 e, uint32_t steps, const char* type, const char* encoding) {
  return "NRRD0004\ntype: " + std::string(type) + "\ndimension: 4\nsizes: " + std::to_string(e.x) + " " +
         std::to_string(e.y) + " " + std::to_string(e.z) + " " + std::to_string(steps) +
         "\nendian: little\nencoding: " + encoding + "\n\n";
}

// The expected 8-bit steps from the whole-file float path (load_float: teem's reader, apply_fill), quantised
// over the range of the valid voxels as SPEC §1 says.
std::vector<std::vector<uint8_t>> expected_codes(const std::filesystem::path& p, const LoadOptions& o) {
  LoadReport r;
  FloatAnimation f = load_float(p, o, &r);
  ValueRange range{r.fill.valid_min, r.fill.valid_max, f.source_type};
  std::vector<std::vector<uint8_t>> out;
  for (const auto& s : f.steps) {
    out.emplace_back();
    for (float v : s) out.back().push_back(quantize_value(v, range));
  }
  return out;
}

std::vector<std::vector<uint8_t>> all_steps(AnimationStream& s) {
  std::vector<std::vector<uint8_t>> out;
  for (uint32_t t = 0; t < s.step_count(); ++t) out.push_back(s.step(t));
  return out;
}

}  // namespace

TEST_CASE("a streamed NRRD, raw or gzip, in chunks, gives the codes of the whole-file float path") {
  pvtc::test::TempDir dir;
  // 1.2 million voxels a step: more than one chunk of the stream's conversion.
  const Extent3 e{128, 96, 100};
  const uint32_t steps = 3;
  const uint64_t nan_every = GENERATE(0, 100003);
  const std::vector<uint8_t> bytes = bytes_of(float_data(e, steps, nan_every));
  write_text_and_bytes(dir / "raw.nrrd", nrrd_header(e, steps, "float", "raw"), bytes);
  write_text_and_bytes(dir / "gz.nrrd", nrrd_header(e, steps, "float", "gzip"), pvtc::test::gzip_bytes(bytes, 6));
  for (const char* name : {"raw.nrrd", "gz.nrrd"}) {
    INFO(name << ", NaN every " << nan_every);
    AnimationStream s = AnimationStream::open(dir / name, {});
    CHECK(s.streams());
    CHECK(s.range_source() == RangeSource::Scanned);
    REQUIRE(s.step_count() == steps);
    CHECK(all_steps(s) == expected_codes(dir / name, {}));
    if (nan_every) CHECK(s.fill().count.non_finite > 0);
    // Going back rewinds (a gzip stream starts again).
    CHECK(s.step(0) == expected_codes(dir / name, {})[0]);
  }
}

TEST_CASE("a streamed raw file and a sequence equal load_float's codes, and 8-bit input stays codes") {
  pvtc::test::TempDir dir;
  const Extent3 e{9, 7, 5};
  const std::vector<float> v = float_data(e, 4);
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(v));
  LoadOptions o;
  o.raw = RawLayout{e, VoxelType::F32, false, 4, {}, 0};
  AnimationStream s = AnimationStream::open(dir / "v.raw", o);
  CHECK(all_steps(s) == expected_codes(dir / "v.raw", o));

  std::filesystem::create_directory(dir / "seq");
  for (uint32_t t = 0; t < 4; ++t) {
    std::vector<float> one(v.begin() + t * e.voxels(), v.begin() + (t + 1) * e.voxels());
    pvtc::test::write_bytes(dir / "seq" / ("s" + std::to_string(t) + ".raw"), bytes_of(one));
  }
  LoadOptions per;
  per.raw = RawLayout{e, VoxelType::F32, false, 1, {}, 0};
  AnimationStream q = AnimationStream::open(dir / "seq", per);
  CHECK(q.step_count() == 4);
  CHECK(all_steps(q) == all_steps(s));
  CHECK(q.range() == s.range());

  pvtc::test::write_bytes(dir / "u8.raw", {0, 7, 255, 3, 9, 200});
  LoadOptions u8;
  u8.raw = RawLayout{{3, 1, 1}, VoxelType::U8, false, 2, {}, 0};
  AnimationStream c = AnimationStream::open(dir / "u8.raw", u8);
  CHECK(c.range_source() == RangeSource::Codes);
  CHECK(all_steps(c) == std::vector<std::vector<uint8_t>>{{0, 7, 255}, {3, 9, 200}});
}

TEST_CASE("a given range skips the range pass, clamps, and counts or refuses fill voxels as it reads") {
  pvtc::test::TempDir dir;
  std::vector<float> v = {-10, 0, 50, 100, NAN, 200};
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(v));
  LoadOptions o;
  o.raw = RawLayout{{3, 1, 1}, VoxelType::F32, false, 2, {}, 0};
  o.range = GivenRange{0, 100};
  AnimationStream s = AnimationStream::open(dir / "v.raw", o);
  CHECK(s.range_source() == RangeSource::Given);
  CHECK(s.range() == ValueRange{0, 100, VoxelType::F32});
  CHECK(s.step(0) == std::vector<uint8_t>{0, 0, 128});
  CHECK(s.fill().count.total() == 0);
  CHECK(s.step(1) == std::vector<uint8_t>{255, 0, 255});  // NaN becomes the minimum's code
  CHECK(s.fill().count.non_finite == 1);

  o.fill = FillPolicy{FillMode::Error};
  AnimationStream e = AnimationStream::open(dir / "v.raw", o);
  CHECK_NOTHROW(e.step(0));
  CHECK_THROWS_WITH(e.step(1), Contains("NaN or infinite") && Contains("--fill"));
}

TEST_CASE("an input that changes between the range pass and the steps is refused") {
  pvtc::test::TempDir dir;
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(std::vector<float>{1, 2, 3, 4}));
  LoadOptions o;
  o.raw = RawLayout{{2, 1, 1}, VoxelType::F32, false, 2, {}, 0};
  AnimationStream s = AnimationStream::open(dir / "v.raw", o);
  CHECK_NOTHROW(s.step(0));
  // Rewritten with the same size: only the modification time tells.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(std::vector<float>{9, 2, 3, 4}));
  std::filesystem::last_write_time(dir / "v.raw",
                                   std::filesystem::last_write_time(dir / "v.raw") + std::chrono::seconds(2));
  CHECK_THROWS_WITH(s.step(1), Contains("changed while it was read"));

  // A sequence: the file of the step being read is checked.
  std::filesystem::create_directory(dir / "seq");
  for (int t = 0; t < 2; ++t)
    pvtc::test::write_bytes(dir / "seq" / ("s" + std::to_string(t) + ".raw"), bytes_of(std::vector<float>{1, 2}));
  o.raw->steps = 1;
  AnimationStream q = AnimationStream::open(dir / "seq", o);
  CHECK_NOTHROW(q.step(0));
  pvtc::test::write_bytes(dir / "seq" / "s1.raw", bytes_of(std::vector<float>{1, 2, 3}));
  CHECK_NOTHROW(q.step(0));
  CHECK_THROWS_WITH(q.step(1), Contains("s1.raw") && Contains("changed while it was read"));
}

TEST_CASE("write_stream makes the bytes write_animation makes, padding and every format included") {
  pvtc::test::TempDir dir;
  const Extent3 e{13, 10, 7};
  const uint32_t steps = GENERATE(1u, 4u, 6u);
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(float_data(e, steps)));
  LoadOptions o;
  o.raw = RawLayout{e, VoxelType::F32, false, steps, {}, 0};
  const Animation a = load_animation(dir / "v.raw", o);
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    INFO(to_string(f) << ", " << steps << " steps");
    EncodeOptions opt;
    opt.format = f;
    write_animation(dir / "whole.pvtc", a, opt, Stage1::Lzo1x1);
    AnimationStream s = AnimationStream::open(dir / "v.raw", o);
    StepSource src{s.extent(), s.spacing(), s.range(), s.step_count(), [&](uint32_t t) { return s.step(t); }};
    write_stream(dir / "streamed.pvtc", src, opt, Stage1::Lzo1x1);
    CHECK(pvtc::test::read_bytes(dir / "whole.pvtc") == pvtc::test::read_bytes(dir / "streamed.pvtc"));
  }
}

TEST_CASE("a stream over a container decodes its groups; a step reader refuses a container") {
  pvtc::test::TempDir dir;
  const Extent3 e{8, 8, 4};
  pvtc::test::write_bytes(dir / "v.raw", bytes_of(float_data(e, 5)));
  LoadOptions o;
  o.raw = RawLayout{e, VoxelType::F32, false, 5, {}, 0};
  const Animation a = load_animation(dir / "v.raw", o);
  EncodeOptions opt;
  opt.format = Format::Raw;
  write_animation(dir / "c.pvtc", a, opt, Stage1::None);
  AnimationStream s = AnimationStream::open(dir / "c.pvtc", {});
  CHECK(s.range_source() == RangeSource::Container);
  CHECK(s.range() == a.range);
  CHECK(all_steps(s) == a.steps);
  CHECK_THROWS_AS(open_step_reader(dir / "c.pvtc", {}), std::invalid_argument);
}
