// The softpipe-3d-stale-tile defect's model (softpipe_tile_cache.h): the cache simulation against the closed
// form the defect's description states, on every CLAMP_TO_EDGE tap configuration, and the defect's reach in
// frames (raw volumes wider than 32 texels only).
#include "reference/softpipe_tile_cache.h"

#include <catch2/catch.hpp>

#include "reference/driver_model.h"
#include "reference/pipeline.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"
#include "tests/support/noisy_blob.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::reference;

TEST_CASE("the tile cache moves exactly the x1 taps of z0 where x straddles a tile edge and z1 = z0 + 1",
          "[reference][defect][softpipe]") {
  uint64_t configurations = 0, moved = 0;
  for (const Extent3 e : {Extent3{130, 70, 20}, Extent3{33, 33, 2}, Extent3{32, 64, 17}, Extent3{257, 3, 3}})
    for (int32_t z0 = 0; z0 < int32_t(e.z); ++z0)
      for (int32_t y0 = 0; y0 < int32_t(e.y); ++y0)
        for (int32_t x0 = 0; x0 < int32_t(e.x); ++x0) {
          const int32_t x1 = std::min(x0 + 1, int32_t(e.x) - 1), y1 = std::min(y0 + 1, int32_t(e.y) - 1);
          for (const int32_t z1 : {z0, std::min(z0 + 1, int32_t(e.z) - 1)}) {
            const auto taps = softpipe_3d_taps(x0, x1, y0, y1, z0, z1);
            const auto reads = softpipe_3d_reads(taps);
            ++configurations;
            const bool aliased = x0 % 32 == 31 && x1 == x0 + 1 && z1 == z0 + 1;
            auto want = taps;
            if (aliased) {
              want[1] = {x1 - 32, y0, z1};
              want[3] = {x1 - 32, y1, z1};
            }
            moved += aliased;
            INFO(e.to_string() << " taps x " << x0 << "-" << x1 << " y " << y0 << "-" << y1 << " z " << z0 << "-"
                               << z1);
            REQUIRE(reads == want);
            for (const TapCoord& r : reads)
              REQUIRE(
                  (r.x >= 0 && r.x < int32_t(e.x) && r.y >= 0 && r.y < int32_t(e.y) && r.z >= 0 && r.z < int32_t(e.z)));
          }
        }
  CHECK(configurations > 400000);
  CHECK(moved > 1000);
}

TEST_CASE("one slice's four taps (2D and 2D-array fetches) never share a cache entry",
          "[reference][defect][softpipe]") {
  for (int32_t z = 0; z < 20; ++z)
    for (int32_t y0 = 0; y0 < 300; ++y0)
      for (int32_t x0 = 0; x0 < 300; ++x0) {
        const auto taps = softpipe_3d_taps(x0, x0 + 1, y0, y0 + 1, z, z);
        REQUIRE(softpipe_3d_reads(taps) == taps);
      }
}

namespace {

Scene oblique(Extent3 e, uint32_t w, uint32_t h) {
  SceneParams p;
  p.rotation_deg = {20, 35, 10};
  p.width = w;
  p.height = h;
  return make_scene(e, {1, 1, 1}, transfer_preset("ct"), p);
}

}  // namespace

TEST_CASE("softpipe's row draws its defect on raw volumes wider than 32 voxels, and only there",
          "[reference][defect][softpipe][render]") {
  const DriverModel& softpipe = driver_model("softpipe");
  REQUIRE(softpipe.defects.has(DefectId::SoftpipeStaleTile3d));
  RenderOptions with, without;
  with.model = softpipe;
  without.model = softpipe.without_defects();
  for (const Extent3 e : {Extent3{40, 20, 12}, Extent3{70, 9, 9}, Extent3{32, 30, 30}, Extent3{24, 64, 40}}) {
    const auto voxels = test::noisy_blob(e, 7, {0.5, 0.5, 0.5, 1.6, 60});
    const FrameVolume vol = frame_volume_raw(e, voxels);
    const Scene scene = oblique(e, 48, 40);
    const bool wide = e.x > 32;
    INFO(e.to_string());
    CHECK((render_frame(scene, vol, with) != render_frame(scene, vol, without)) == wide);
    // The defect is the row's only difference from its defect-free self: llvmpipe's row has none.
    CHECK(driver_model("llvmpipe").defects.empty());
  }
}

TEST_CASE("the reference draws two pipelines and refuses other combinations", "[reference][defect][render]") {
  CHECK(pipeline_kind(driver_model("llvmpipe")) == PipelineKind::Fixed8);
  CHECK(pipeline_kind(driver_model("softpipe")) == PipelineKind::Float32);
  DriverModel mixed = driver_model("llvmpipe");
  mixed.blend = BlendModel::Float32;
  CHECK_THROWS_AS(pipeline_kind(mixed), UnsupportedError);
  CHECK_THROWS_AS(check_renders(mixed, 8, 8), UnsupportedError);
  DriverModel fixed_with_defect = driver_model("llvmpipe");
  fixed_with_defect.defects.add(DefectId::SoftpipeStaleTile3d);
  CHECK_THROWS_AS(pipeline_kind(fixed_with_defect), UnsupportedError);
  CHECK_THROWS_AS(pipeline_kind(driver_model("nvidia")), UnsupportedError);
}

TEST_CASE("the defect table: unique names, one row per id, sets", "[reference][defect]") {
  for (const DriverDefect& d : kDriverDefects) {
    CHECK(find_defect(d.name) == &d);
    CHECK(find_driver_model(d.driver) != nullptr);
    CHECK(find_driver_model(d.driver)->defects.has(d.id));
  }
  CHECK(find_defect("nope") == nullptr);
  DefectSet s;
  CHECK(s.empty());
  s.add(DefectId::SoftpipeStaleTile3d);
  CHECK(s.names() == "softpipe-3d-stale-tile");
  CHECK(s.reaches(Format::Raw));
  CHECK_FALSE(s.reaches(Format::PVTC));
  CHECK(s.contains(DefectSet{}));
  CHECK(DefectSet{}.minus(s).empty());
  CHECK(driver_model("softpipe").describe() == "softpipe with defect softpipe-3d-stale-tile");
  CHECK(driver_model("softpipe").without_defects().describe() == "softpipe");
}
