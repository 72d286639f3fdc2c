#include "container/container.h"

#include <tbb/task_arena.h>

#include <catch2/catch.hpp>

#include "container/forge_test.h"
#include "container/stage1.h"
#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;

namespace {
EncodeOptions raw_options() {
  EncodeOptions o;
  o.format = Format::Raw;
  return o;
}
}  // namespace

TEST_CASE("raw animation round trip through the container, every stage-1 codec", "[container]") {
  test::TempDir dir;
  Animation a = test::small_animation({13, 7, 5}, 4);
  for (Stage1 s : {Stage1::None, Stage1::Lzo1x1, Stage1::Lzo1x999}) {
    DYNAMIC_SECTION(to_string(s)) {
      auto path = dir / "a.pvtc";
      write_animation(path, a, raw_options(), s);
      ContainerReader r = ContainerReader::open(path);
      const ContainerHeader& h = r.header();
      CHECK(h.format == Format::Raw);
      CHECK(h.layout == Layout::Linear);
      CHECK(h.stage1 == s);
      CHECK(h.extent == a.extent);
      CHECK(h.spacing == a.spacing);
      CHECK(h.range == a.range);
      CHECK(h.steps == 4);
      REQUIRE(r.group_count() == 4);
      for (uint32_t g = 0; g < 4; ++g) {
        CHECK(r.entry(g).decoded_size == a.extent.voxels());
        CHECK(r.read_group(g) == a.steps[g]);
      }
      GroupBuffers b;  // reused group after group, in any order
      for (uint32_t g : {2u, 0u, 3u, 1u, 1u}) {
        const std::span<const uint8_t> p = r.read_group_into(g, b);
        CHECK(std::vector<uint8_t>(p.begin(), p.end()) == a.steps[g]);
      }
      if (s == Stage1::None) CHECK(r.entry(0).stored_size == r.entry(0).decoded_size);
      // load_group: the same bytes, mapped from the file where there is no stage 1, and movable.
      for (uint32_t g : {3u, 0u, 2u}) {
        GroupBytes loaded = r.load_group(g);
        CHECK(loaded.mapped() == (s == Stage1::None));
        GroupBytes moved = std::move(loaded);
        CHECK(loaded.bytes().empty());
        CHECK(std::vector<uint8_t>(moved.bytes().begin(), moved.bytes().end()) == a.steps[g]);
      }
    }
  }
}

TEST_CASE("LZO1X shrinks a compressible group and both levels decode with the one safe decoder", "[container]") {
  std::vector<uint8_t> payload(1 << 16);
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i / 64);
  auto fast = stage1_compress(Stage1::Lzo1x1, payload);
  auto best = stage1_compress(Stage1::Lzo1x999, payload);
  CHECK(fast.size() < payload.size() / 4);
  CHECK(best.size() <= fast.size());
  CHECK(stage1_decompress(Stage1::Lzo1x1, fast, payload.size()) == payload);
  CHECK(stage1_decompress(Stage1::Lzo1x999, best, payload.size()) == payload);
}

TEST_CASE("header fields and encoding options survive the round trip", "[container]") {
  test::TempDir dir;
  ContainerHeader h;
  h.format = Format::EPVTC;
  h.layout = Layout::BlockArray;
  h.stage1 = Stage1::Lzo1x1;
  h.extent = {6, 5, 3};
  h.spacing = {0.5, 0.25, 3.0};
  h.steps = 7;
  h.range = {-1024, 3071, VoxelType::I16};
  h.encoding.format = Format::EPVTC;
  h.encoding.quality = Quality::Max;
  h.encoding.profile = DecodeProfile::Nvidia;
  h.encoding.ccc = CccFormula::Thesis;
  h.encoding.even_precision = true;
  // The container does not interpret payloads: any bytes of the right size are a group.
  uint64_t size = *group_bytes(Format::EPVTC, h.extent);
  REQUIRE(size == 2 * 2 * 3 * 16);
  auto payload = [&](uint32_t g) {
    std::vector<uint8_t> p(size);
    for (size_t i = 0; i < p.size(); ++i) p[i] = uint8_t(i * 7 + g);
    return p;
  };
  write_container(dir / "e.pvtc", h, payload);
  ContainerReader r = ContainerReader::open(dir / "e.pvtc");
  const ContainerHeader& got = r.header();
  CHECK(got.format == h.format);
  CHECK(got.layout == h.layout);
  CHECK(got.stage1 == h.stage1);
  CHECK(got.extent == h.extent);
  CHECK(got.spacing == h.spacing);
  CHECK(got.range == h.range);
  CHECK(got.steps == 7);
  CHECK(got.encoding.quality == Quality::Max);
  CHECK(got.encoding.profile == DecodeProfile::Nvidia);
  CHECK(got.encoding.ccc == CccFormula::Thesis);
  CHECK(got.encoding.even_precision);
  REQUIRE(r.group_count() == 3);  // 7 steps in groups of 3
  for (uint32_t g = 0; g < 3; ++g) CHECK(r.read_group(g) == payload(g));
}

TEST_CASE("groups are named with the steps they hold, padding excluded", "[container]") {
  ContainerHeader h;
  h.format = Format::PVTC;
  h.steps = 98;
  CHECK(describe_group(h, 0) == "group 0 (steps 0-2)");
  CHECK(describe_group(h, 32) == "group 32 (steps 96-97)");
  h.format = Format::Raw;
  CHECK(describe_group(h, 5) == "group 5 (step 5)");
}

TEST_CASE("the written file is the same bytes for one thread and many", "[container]") {
  test::TempDir dir;
  Animation a = test::small_animation({17, 9, 4}, 9);
  tbb::task_arena one(1);
  one.execute([&] { write_animation(dir / "one.pvtc", a, raw_options(), Stage1::Lzo1x999); });
  write_animation(dir / "many.pvtc", a, raw_options(), Stage1::Lzo1x999);
  CHECK(test::read_bytes(dir / "one.pvtc") == test::read_bytes(dir / "many.pvtc"));
}

TEST_CASE("a writer destroyed before commit leaves an earlier file of that name intact", "[container]") {
  test::TempDir dir;
  auto path = dir / "keep.pvtc";
  Animation a = test::small_animation({4, 4, 2}, 3);
  write_animation(path, a, raw_options(), Stage1::None);
  auto before = test::read_bytes(path);
  {
    ContainerWriter w(path, header_for(a, raw_options(), Stage1::Lzo1x1));
    w.add_group(a.steps[0]);
    // destroyed here without commit, as if encoding had thrown half-way
  }
  CHECK(test::read_bytes(path) == before);
  {
    ContainerWriter w(path, header_for(a, raw_options(), Stage1::Lzo1x1));
    w.add_group(a.steps[0]);
    CHECK_THROWS_AS(w.commit(), std::invalid_argument);  // two groups missing
  }
  CHECK(test::read_bytes(path) == before);
  int entries = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path())) (void)e, ++entries;
  CHECK(entries == 1);  // no temporary left behind
}

TEST_CASE("a producer that throws leaves no file and the error reaches the caller", "[container]") {
  test::TempDir dir;
  Animation a = test::small_animation({4, 4, 2}, 6);
  ContainerHeader h = header_for(a, raw_options(), Stage1::Lzo1x1);
  auto produce = [&](uint32_t g) -> std::vector<uint8_t> {
    if (g == 4) throw std::runtime_error("encoder failed");
    return a.steps[g];
  };
  CHECK_THROWS_WITH(write_container(dir / "x.pvtc", h, produce), "encoder failed");
  CHECK_FALSE(std::filesystem::exists(dir / "x.pvtc"));
}

TEST_CASE("stage-1 names parse, including the CLI's fast and best", "[container]") {
  CHECK(parse_stage1("none") == Stage1::None);
  CHECK(parse_stage1("fast") == Stage1::Lzo1x1);
  CHECK(parse_stage1("best") == Stage1::Lzo1x999);
  CHECK(parse_stage1("lzo1x-999") == Stage1::Lzo1x999);
  CHECK_FALSE(parse_stage1("zstd"));
  CHECK(to_string(Stage1::Lzo1x1) == "lzo1x-1");
}
