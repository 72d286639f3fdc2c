// The player on damaged files (issue #8): a group that fails its checksum, whose LZO stream is bad, or that
// was cut off while playing stops the play naming the file, the group, its steps and the problem, or with
// OnError::Skip is skipped; either way the loader threads end and no staging memory is left behind.
// Also: the interactive path (the window's) may jump backwards, which restarts the loaders.
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include <xxhash.h>

#include "container/container.h"
#include "container/layout.h"
#include "player/play_schedule.h"
#include "player/player.h"
#include "player/random_container_test.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/endian.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::player;

namespace {

gpu::GlContext& context() {
  static gpu::GlContext ctx;
  return ctx;
}

void write_container(const std::filesystem::path& path, Format f, Stage1 s1, Extent3 e, uint32_t steps) {
  test::write_random_container(path, f, s1, e, steps, steps * 7 + 3);
}

uint64_t group_offset(const std::filesystem::path& path, uint32_t g) {
  return ContainerReader::open(path).entry(g).offset;
}

void flip_byte(const std::filesystem::path& path, uint64_t at) {
  std::vector<uint8_t> b = test::read_bytes(path);
  b[at] ^= 0x5a;
  test::write_bytes(path, b);
}

PlayOptions small_options(Pipeline p) {
  PlayOptions o;
  o.width = 20;
  o.height = 16;
  o.slices = 6;
  o.pipeline = p;
  o.ring_slots = 2;
  return o;
}

const Extent3 kExtent{12, 8, 4};

}  // namespace

TEST_CASE("skip mode: a damaged group is reported each time it is needed and its frames are not rendered",
          "[player][gl][fault]") {
  test::TempDir dir;
  const auto path = dir / "bad.pvtc";
  write_container(path, Format::PVTC, Stage1::Lzo1x1, kExtent, 9);  // groups 0-2, three steps each
  flip_byte(path, group_offset(path, 1) + 3);
  for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded}) {
    PlayOptions o = small_options(p);
    o.frames = 18;
    o.on_error = OnError::Skip;
    std::vector<std::string> skipped;
    std::vector<uint32_t> played;
    o.on_skip = [&](const std::string& m) { skipped.push_back(m); };
    o.on_frame = [&](const FrameTiming& ft, const gpu::SliceRenderer*) { played.push_back(ft.step); };
    const PlayStats st = play(context(), path, o);
    REQUIRE(skipped.size() == 2);  // once per pass
    for (const auto& m : skipped) {
      CHECK_THAT(
          m, Catch::StartsWith(path.string() + ": skipping a damaged group: group 1 (steps 3-5): checksum mismatch"));
    }
    CHECK(st.skipped_groups == 2);
    CHECK(st.skipped_frames == 6);
    CHECK(st.frames == 12);
    CHECK(played == std::vector<uint32_t>{0, 1, 2, 6, 7, 8, 0, 1, 2, 6, 7, 8});
    CHECK(st.staging_bytes_left == 0);
  }
}

TEST_CASE("a bad LZO stream under a valid checksum is named as such, stop and skip", "[player][gl][fault]") {
  test::TempDir dir;
  const auto path = dir / "lzo.pvtc";
  write_container(path, Format::EPVTC, Stage1::Lzo1x1, kExtent, 9);
  {
    namespace cl = container_layout;
    const ContainerReader r = ContainerReader::open(path);
    const GroupEntry e = r.entry(2);
    std::vector<uint8_t> b = test::read_bytes(path);
    // An LZO1X stream ends with the marker 0x11 0 0: without it the safe decoder overruns its input.
    std::fill(b.begin() + long(e.offset + e.stored_size - 3), b.begin() + long(e.offset + e.stored_size),
              uint8_t(0xff));
    uint8_t* entry = b.data() + cl::kHeaderBytes + 2 * cl::kEntryBytes;
    store_le64(entry + cl::kEntryChecksumAt, cl::checksum({b.data() + e.offset, e.stored_size}));
    const uint64_t n = uint64_t(r.group_count()) * cl::kEntryBytes;
    store_le64(b.data() + cl::kHeaderBytes + n, cl::checksum({b.data() + cl::kHeaderBytes, n}));
    test::write_bytes(path, b);
  }
  PlayOptions o = small_options(Pipeline::Threaded);
  try {
    play(context(), path, o);
    FAIL("play accepted a bad LZO stream");
  } catch (const FileError& err) {
    const std::string what = err.what();
    CHECK_THAT(what, Catch::Contains("cannot play step 6: group 2 (steps 6-8)"));
    CHECK_THAT(what, Catch::Contains("LZO") || Catch::Contains("lzo"));
    CHECK_THAT(what, !Catch::Contains("checksum"));
  }
  o.on_error = OnError::Skip;
  std::vector<std::string> skipped;
  o.on_skip = [&](const std::string& m) { skipped.push_back(m); };
  const PlayStats st = play(context(), path, o);
  REQUIRE(skipped.size() == 1);
  CHECK_THAT(skipped[0], Catch::Contains("skipping a damaged group: group 2 (steps 6-8)"));
  CHECK(st.frames == 6);
  CHECK(st.staging_bytes_left == 0);
}

TEST_CASE("a file cut off while playing stops the play at the first group it lost", "[player][gl][fault]") {
  test::TempDir dir;
  const auto path = dir / "cut.pvtc";
  write_container(path, Format::PVTC, Stage1::None, kExtent, 30);  // 10 groups
  const uint64_t cut = group_offset(path, 5) + 10;
  for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded}) {
    write_container(path, Format::PVTC, Stage1::None, kExtent, 30);
    PlayOptions o = small_options(p);
    uint64_t frames = 0;
    // After frame 2 the ring (2 slots) holds loads 1-2 at most: group 5 is read after the cut.
    o.on_frame = [&](const FrameTiming&, const gpu::SliceRenderer*) {
      if (++frames == 3) std::filesystem::resize_file(path, cut);
    };
    try {
      play(context(), path, o);
      FAIL("play went on past the end of a truncated file");
    } catch (const FileError& err) {
      const std::string what = err.what();
      CHECK_THAT(what, Catch::StartsWith(path.string() + ": cannot play step 15: "));
      CHECK_THAT(what, Catch::Contains("group 5 (steps 15-17)"));
      CHECK_THAT(what, Catch::Contains("the file ended early"));
    }
    CHECK(frames == 15);
  }
}

TEST_CASE("skip mode on a file with nothing left to play ends with an error, even looping", "[player][gl][fault]") {
  test::TempDir dir;
  const auto path = dir / "empty.pvtc";
  for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded}) {
    write_container(path, Format::Raw, Stage1::Lzo1x1, kExtent, 5);
    const uint64_t payloads = group_offset(path, 0);
    PlayOptions o = small_options(p);
    o.loop = true;  // no stop flag: only the error can end it
    o.on_error = OnError::Skip;
    uint64_t skipped = 0;
    o.on_skip = [&](const std::string&) { ++skipped; };
    // Once the first group is up, every payload goes (the header and index were read at open).
    o.on_upload = [&](uint32_t, const gpu::GroupTexture&) {
      if (std::filesystem::file_size(path) > payloads) std::filesystem::resize_file(path, payloads);
    };
    CHECK_THROWS_WITH(play(context(), path, o), Catch::Contains("no group can be played: the last 5 loads failed") &&
                                                    Catch::Contains("the file ended early"));
    CHECK(skipped >= 5);
  }
}

TEST_CASE("interactive play: any order of positions shows the right step, jumps restart the loaders", "[player][gl]") {
  test::TempDir dir;
  const auto path = dir / "seek.pvtc";
  write_container(path, Format::PVTC, Stage1::Lzo1x1, kExtent, 11);  // groups 0-3, the last one partial
  const ContainerReader reader = ContainerReader::open(path);
  std::vector<uint64_t> want;
  for (uint32_t g = 0; g < reader.group_count(); ++g) {
    const auto b = reader.read_group(g);
    want.push_back(XXH3_64bits(b.data(), b.size()));
  }
  const std::vector<uint64_t> positions{0, 1, 2, 3, 4, 5, 4, 3, 2, 1, 0, 1, 10, 11, 12, 40, 3, 3, 9, 8, 7, 6};
  for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded}) {
    PlayOptions o = small_options(p);
    size_t next = 0;
    o.next_frame = [&](FrameRequest& r) {
      if (next == positions.size()) return false;
      r.position = positions[next++];
      r.rotation_deg = view_rotation(r.position);
      return true;
    };
    std::vector<uint32_t> steps, uploads;
    o.on_upload = [&](uint32_t g, const gpu::GroupTexture& t) {
      uploads.push_back(g);
      const auto b = t.read_back();
      CHECK(XXH3_64bits(b.data(), b.size()) == want[g]);
    };
    o.on_frame = [&](const FrameTiming& ft, const gpu::SliceRenderer*) { steps.push_back(ft.step); };
    const PlayStats st = play(context(), path, o);
    REQUIRE(steps.size() == positions.size());
    for (size_t i = 0; i < positions.size(); ++i) CHECK(steps[i] == positions[i] % 11);
    // A group is uploaded exactly when the position moves into another group.
    std::vector<uint32_t> want_uploads;
    for (size_t i = 0; i < positions.size(); ++i) {
      const uint32_t g = group_of_step(Format::PVTC, uint32_t(positions[i] % 11));
      if (i == 0 || g != group_of_step(Format::PVTC, uint32_t(positions[i - 1] % 11))) want_uploads.push_back(g);
    }
    CHECK(uploads == want_uploads);
    CHECK(st.staging_bytes_left == 0);
  }
}
