// IoMode::Direct: the same stored bytes as cached reads, for groups that start and end anywhere inside
// a block, in a buffer no larger than read_buffer_bytes(); a file cut short while open is an error
// naming the group, as with cached reads.
#include <catch2/catch.hpp>

#include "container/container.h"
#include "container/forge_test.h"
#include "container/write.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;

namespace {

// Direct reads need a file system that does them (tmpfs only since Linux 6.6): elsewhere the test says
// so and checks nothing rather than failing on the machine instead of the code.
std::optional<ContainerReader> open_direct(const std::filesystem::path& path) {
  try {
    return ContainerReader::open(path, IoMode::Direct);
  } catch (const UnsupportedError& e) {
    const std::string what = e.what();
    REQUIRE_THAT(what, Catch::Contains("direct reads (O_DIRECT) are not supported by the file system"));
    WARN("not checked here: " << what);
    return std::nullopt;
  }
}

}  // namespace

TEST_CASE("direct reads return the stored bytes of every group, aligned or not", "[container]") {
  test::TempDir dir;
  // 13×7×5 raw voxels: 455-byte groups, so no group but the first starts on a block boundary; with LZO
  // every group has its own size.
  for (Stage1 s : {Stage1::None, Stage1::Lzo1x1}) {
    DYNAMIC_SECTION(to_string(s)) {
      const auto path = dir / "a.pvtc";
      EncodeOptions o;
      o.format = Format::Raw;
      write_animation(path, test::small_animation({13, 7, 5}, 40), o, s);
      const ContainerReader cached = ContainerReader::open(path);
      CHECK(cached.io() == IoMode::Cached);
      const std::optional<ContainerReader> direct = open_direct(path);
      if (!direct) continue;
      CHECK(direct->io() == IoMode::Direct);
      std::vector<uint8_t> buffer;  // reused, as the player does
      for (uint32_t g = 0; g < direct->group_count(); ++g) {
        INFO("group " << g);
        const std::span<const uint8_t> bytes = direct->read_stored_into(g, buffer);
        const std::vector<uint8_t> want = cached.read_stored(g);
        CHECK(std::vector<uint8_t>(bytes.begin(), bytes.end()) == want);
        CHECK(bytes.data() >= buffer.data());
        CHECK(bytes.data() + bytes.size() <= buffer.data() + buffer.size());
        CHECK(buffer.size() <= direct->read_buffer_bytes());
        CHECK(direct->read_stored(g) == want);
        CHECK(direct->read_group(g) == cached.read_group(g));
      }
    }
  }
}

TEST_CASE("a file cut short while open fails a direct read with the group named", "[container]") {
  test::TempDir dir;
  const auto path = dir / "cut.pvtc";
  EncodeOptions o;
  o.format = Format::Raw;
  write_animation(path, test::small_animation({64, 64, 4}, 6), o, Stage1::None);  // 16 KiB groups
  const std::optional<ContainerReader> direct = open_direct(path);
  if (!direct) return;
  const uint64_t cut = direct->entry(3).offset + 5000;  // inside group 3, not on a block boundary
  std::filesystem::resize_file(path, cut);
  std::vector<uint8_t> buffer;
  CHECK_NOTHROW(direct->read_stored_into(2, buffer));
  CHECK_THROWS_WITH(direct->read_stored_into(3, buffer),
                    Catch::Contains("group 3 (step 3)") && Catch::Contains("the file ended early"));
  CHECK_THROWS_WITH(direct->read_stored_into(5, buffer), Catch::Contains("the file ended early"));
}
