// The player on a real GL context (llvmpipe on CI): every step played is the step decoded from the file,
// staging memory does not grow with T, a damaged group stops the play naming it, and a frame equals
// gpu::SliceRenderer's image of the same view.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <thread>

#include <xxhash.h>

#include "container/container.h"
#include "gpu/slice_renderer.h"
#include "player/page_cache.h"
#include "player/play_schedule.h"
#include "player/player.h"
#include "player/random_container_test.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::player;

namespace {

gpu::GlContext& context() {
  static gpu::GlContext ctx;  // surfaceless: llvmpipe where there is no GPU
  return ctx;
}

uint64_t xxh3(std::span<const uint8_t> b) { return XXH3_64bits(b.data(), b.size()); }

void write_container(const std::filesystem::path& path, Format f, Stage1 s1, Extent3 e, uint32_t steps) {
  test::write_random_container(path, f, s1, e, steps, uint32_t(steps) * 31 + uint32_t(f));
}

PlayOptions small_options(Pipeline p) {
  PlayOptions o;
  o.width = 24;
  o.height = 20;
  o.slices = 8;
  o.pipeline = p;
  o.ring_slots = 2;
  return o;
}

}  // namespace

TEST_CASE("every group uploaded is the group in the file, every frame the step it should be", "[player][gl]") {
  test::TempDir dir;
  const Extent3 e{18, 10, 5};
  const uint32_t steps = 7;
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC})
    for (Stage1 s1 : {Stage1::None, Stage1::Lzo1x1})
      for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded})
        for (IoMode io : {IoMode::Cached, IoMode::Direct}) {
          const auto path = dir / (std::string(to_string(f)) + "-" + std::string(to_string(s1)) + ".pvtc");
          if (!std::filesystem::exists(path)) write_container(path, f, s1, e, steps);
          const ContainerReader reader = ContainerReader::open(path);
          std::map<uint32_t, uint64_t> want;
          for (uint32_t g = 0; g < reader.group_count(); ++g) want[g] = xxh3(reader.read_group(g));

          PlayOptions o = small_options(p);
          o.io = io;
          o.frames = 2 * steps + 1;  // wraps around: the first group is uploaded again
          std::vector<uint32_t> uploaded, played;
          o.on_upload = [&](uint32_t g, const gpu::GroupTexture& t) {
            uploaded.push_back(g);
            CHECK(xxh3(t.read_back()) == want[g]);
          };
          o.on_frame = [&](const FrameTiming& ft, const gpu::SliceRenderer*) { played.push_back(ft.step); };
          INFO(path.filename().string() << (p == Pipeline::Serial ? " serial " : " threaded ") << to_string(io));
          const PlayStats st = play(context(), path, o);
          CHECK(st.frames == o.frames);
          REQUIRE(played.size() == o.frames);
          for (uint64_t i = 0; i < o.frames; ++i) CHECK(played[i] == i % steps);
          const PlaySchedule sched(f, steps);
          REQUIRE(uploaded.size() == sched.loads_for(o.frames));
          for (size_t n = 0; n < uploaded.size(); ++n) CHECK(uploaded[n] == sched.load_group(n));
          CHECK(st.uploads == uploaded.size());
        }
}

TEST_CASE("a direct play reads around the page cache, a cached one through it", "[player][gl]") {
  test::TempDir dir;
  const auto path = dir / "big.pvtc";
  write_container(path, Format::Raw, Stage1::None, {64, 64, 64}, 8);  // 2 MiB in 256 KiB groups
  for (IoMode io : {IoMode::Direct, IoMode::Cached}) {
    INFO(to_string(io));
    PlayOptions o = small_options(Pipeline::Threaded);
    o.render = false;
    o.io = io;
    o.cache = CacheMode::Cold;
    PlayStats st;
    try {
      st = play(context(), path, o);
    } catch (const UnsupportedError& e) {  // a file system without O_DIRECT (tmpfs before Linux 6.6)
      REQUIRE_THAT(e.what(), Catch::Contains("not supported by the file system"));
      WARN("not checked here: " << e.what());
      continue;
    }
    CHECK(st.io == to_string(io));
    if (st.cache_resident_after > 0.01) {  // tmpfs, say: its pages are the file and never dropped
      WARN("not checked here: the page cache kept the file after DONTNEED");
      continue;
    }
    // Direct: only the header and index pages went through the cache.
    if (io == IoMode::Direct) CHECK(resident_fraction(path) < 0.01);
    if (io == IoMode::Cached) CHECK(resident_fraction(path) > 0.99);
  }
}

TEST_CASE("staging memory is bounded by the ring, not by the number of steps", "[player][gl]") {
  test::TempDir dir;
  const Extent3 e{16, 16, 8};
  const uint64_t bytes = *group_bytes(Format::PVTC, e);
  std::vector<PlayStats> runs;
  for (uint32_t steps : {12u, 48u}) {
    const auto path = dir / ("t" + std::to_string(steps) + ".pvtc");
    write_container(path, Format::PVTC, Stage1::Lzo1x1, e, steps);
    PlayOptions o = small_options(Pipeline::Threaded);
    o.render = false;
    o.loaders = 3;
    o.ring_slots = 2;
    // A slow GL thread: the loaders run as far ahead as the ring lets them, for T as for 4T steps.
    o.on_upload = [](uint32_t, const gpu::GroupTexture&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    };
    runs.push_back(play(context(), path, o));
  }
  for (const PlayStats& st : runs) {
    CHECK(st.ring_high_water == 2);
    // The ring's slots plus what each loader holds while it reads and decompresses (stored + decoded).
    CHECK(st.peak_staging_bytes <= (2 + 3) * 2 * bytes);
  }
  CHECK(runs[1].uploads == 4 * runs[0].uploads);
}

TEST_CASE("a damaged group stops the play with an error naming the step and the group", "[player][gl]") {
  test::TempDir dir;
  const Extent3 e{12, 8, 4};
  const auto path = dir / "bad.pvtc";
  write_container(path, Format::PVTC, Stage1::None, e, 9);
  uint64_t at = 0;
  {
    const ContainerReader r = ContainerReader::open(path);
    at = r.entry(1).offset + 5;
  }
  std::vector<uint8_t> b = test::read_bytes(path);
  b[at] ^= 0x5a;
  test::write_bytes(path, b);
  for (Pipeline p : {Pipeline::Serial, Pipeline::Threaded}) {
    PlayOptions o = small_options(p);
    uint64_t frames = 0;
    o.on_frame = [&](const FrameTiming&, const gpu::SliceRenderer*) { ++frames; };
    try {
      play(context(), path, o);
      FAIL("play accepted a damaged group");
    } catch (const FileError& err) {
      const std::string what = err.what();
      CHECK_THAT(what, Catch::Contains("cannot play step 3"));
      CHECK_THAT(what, Catch::Contains("group 1 (steps 3-5)"));
      CHECK_THAT(what, Catch::Contains("checksum"));
    }
    CHECK(frames == 3);  // steps 0-2 played, nothing from the bad group
  }
}

TEST_CASE("a player frame is SliceRenderer's image of the same view", "[player][gl]") {
  std::mt19937 rng(5);
  const Extent3 e{13, 11, 6};
  for (Format f : {Format::Raw, Format::EPVTC}) {
    std::vector<uint8_t> payload(*group_bytes(f, e));
    for (auto& v : payload) v = uint8_t(rng());
    gpu::GroupTexture tex(context(), f, e);
    tex.upload(payload);
    reference::SceneParams sp;
    sp.width = 40;
    sp.height = 32;
    sp.rotation_deg = view_rotation(17);
    const reference::Scene scene = reference::make_scene(e, {1, 1, 2}, reference::transfer_preset("vorticity"), sp);
    gpu::SliceRenderer want(context(), scene);
    reference::Scene first = scene;
    first.rotation_deg = {0, 0, 0};
    gpu::SliceRenderer got(context(), first);
    got.set_rotation(sp.rotation_deg);  // the turn, not the construction, sets this view
    const uint32_t channel = f == Format::Raw ? 0 : 2;
    got.render(tex, channel);
    CHECK(got.read_rgba8() == want.render(tex, channel));
  }
}
