// Empty-space skipping (empty_space.h): brick jumps only pass over slices whose first taps are in the brick,
// coarse bricks are empty only where the fine ones are, and frames with every level in use are byte for byte
// those drawn without skipping.
#include "reference/empty_space.h"
#include "tests/support/noisy_blob.h"

#include <random>

#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "reference/sample_fetch.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using namespace pvtc::reference;

namespace {

// A small blob in one corner of a larger volume: empty bricks of every level around it.
FrameVolume corner_blob(Format f, Extent3 e) {
  const test::BlobShape shape{0.3, 0.35, 0.4, 4.0, 30};
  const auto s0 = test::noisy_blob(e, 1, shape), s1 = test::noisy_blob(e, 2, shape), s2 = test::noisy_blob(e, 3, shape);
  if (f == Format::Raw) return frame_volume_raw(e, s1);
  const std::span<const uint8_t> spans[] = {s0, s1, s2};
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  return frame_volume_group(f, e, encode_group(opt, e, spans), 1, DecodeProfile::Llvmpipe);
}

// Two small blobs at opposite corners of a cube of 160³ (radius 16 texels, within 64³ bricks 0 and 2 along
// each axis): between them, along the diagonal, a 64³ brick with nothing in it, which no per-tile slice range
// can leave out (there is something in front of it and behind it).
FrameVolume two_blobs(Format f, Extent3 e) {
  const test::BlobShape near{0.12, 0.12, 0.12, 10.0, 30}, far{0.92, 0.92, 0.92, 10.0, 30};
  std::vector<uint8_t> steps[3];
  for (uint32_t s = 0; s < 3; ++s) {
    steps[s] = test::noisy_blob(e, 10 + s, near);
    const std::vector<uint8_t> b = test::noisy_blob(e, 20 + s, far);
    for (size_t i = 0; i < b.size(); ++i) steps[s][i] = std::max(steps[s][i], b[i]);
  }
  if (f == Format::Raw) return frame_volume_raw(e, steps[1]);
  const std::span<const uint8_t> spans[] = {steps[0], steps[1], steps[2]};
  EncodeOptions opt;
  opt.format = f;
  opt.quality = Quality::Fast;
  opt.profile = DecodeProfile::Llvmpipe;
  return frame_volume_group(f, e, encode_group(opt, e, spans), 1, DecodeProfile::Llvmpipe);
}

}  // namespace

TEST_CASE("a brick or box jump passes only over slices whose first taps are in it", "[reference][empty_space]") {
  const Extent3 e{70, 61, 53};
  const FrameVolume vol = frame_volume_raw(e, std::vector<uint8_t>(e.voxels(), 0));
  const std::array<double, 3> rotations[] = {{0, 0, 0}, {0, 1e-3, 0}, {90, 0, 1e-4}, {31, 17, 5}, {-61, 117, 205}};
  std::mt19937 rng(3);
  for (Format f : {Format::Raw, Format::PVTC})
    for (const auto& rot : rotations) {
      SceneParams p;
      p.rotation_deg = rot;
      p.width = 40;
      p.height = 36;
      p.slices = 211;
      const Scene scene = make_scene(e, {1, 1.1, 1.3}, transfer_preset("vorticity"), p);
      const SliceGeometry g = slice_geometry(scene);
      FrameVolume fv = vol;
      if (f != Format::Raw) {  // the texture of a PVTC volume of this extent (padded), contents irrelevant here
        fv.format = f;
        fv.texture = padded_extent(f, e);
        fv.texels.assign(fv.texture.voxels(), 0);
      }
      const SampleFetch fetch(scene, fv);
      uint64_t jumped = 0, checked = 0;
      for (int n = 0; n < 200; ++n) {
        const uint32_t px = rng() % scene.width, py = rng() % scene.height;
        const float fx = float(px) + 0.5f, fy = float(py) + 0.5f;
        const BrickRay ray(g, fx, fy, fetch.texel_scale(f));
        std::vector<SampleTaps> taps(g.slices.size());
        std::vector<bool> inside(g.slices.size());
        for (uint32_t k = 0; k < g.slices.size(); ++k) {
          const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
          inside[k] = inside_volume(v);
          taps[k] = fetch.taps(f, v);
        }
        for (uint32_t k = 0; k < g.slices.size(); ++k) {
          if (!inside[k]) continue;
          {  // a box of any size around the sample, reaching past the texture by up to a brick of 64
            const SampleTaps& t = taps[k];
            const int32_t i0[3] = {t.x.i0, t.y.i0, t.z.i0},
                          size[3] = {int32_t(fv.texture.x), int32_t(fv.texture.y), int32_t(fv.texture.z)};
            TexelBox box;
            for (size_t a = 0; a < 3; ++a) {
              const int32_t lo = std::max(-64, i0[a] - int32_t(rng() % 40));
              const int32_t hi = std::min(size[a] + 64, i0[a] + 1 + int32_t(rng() % 40));
              box.first[a] = lo, box.edge[a] = hi - lo;
            }
            const uint32_t last = ray.last_slice_in_box(k, box);
            REQUIRE(last >= k);
            REQUIRE(last < g.slices.size());
            jumped += last - k;
            for (uint32_t j = k + 1; j <= last; ++j) {
              if (!inside[j]) continue;
              const int32_t tj[3] = {taps[j].x.i0, taps[j].y.i0, taps[j].z.i0};
              for (size_t a = 0; a < 3; ++a) {
                INFO("rotation " << rot[0] << " " << rot[1] << " " << rot[2] << ", pixel " << px << " " << py
                                 << ", slice " << k << " → " << j << ", axis " << a << ", box " << box.first[a] << " + "
                                 << box.edge[a]);
                REQUIRE(tj[a] >= box.first[a]);
                REQUIRE(tj[a] < box.first[a] + box.edge[a]);
              }
              ++checked;
            }
          }
          for (uint32_t shift : kBrickShift) {
            const SampleTaps& t = taps[k];
            const uint32_t last = ray.last_slice_in_brick(k, t.x.i0, t.y.i0, t.z.i0, shift);
            REQUIRE(last >= k);
            REQUIRE(last < g.slices.size());
            jumped += last - k;
            for (uint32_t j = k + 1; j <= last; ++j) {
              if (!inside[j]) continue;  // discarded by the shader: nothing to skip
              INFO("rotation " << rot[0] << " " << rot[1] << " " << rot[2] << ", pixel " << px << " " << py
                               << ", slice " << k << " → " << j << ", brick edge " << (1u << shift));
              REQUIRE(taps[j].x.i0 >> shift == t.x.i0 >> shift);
              REQUIRE(taps[j].y.i0 >> shift == t.y.i0 >> shift);
              REQUIRE(taps[j].z.i0 >> shift == t.z.i0 >> shift);
              ++checked;
            }
          }
        }
      }
      CHECK(jumped > 1000);  // the jumps are not all empty
      CHECK(checked > 1000);
    }
}

TEST_CASE("coarse bricks are empty only where every finer brick is", "[reference][empty_space]") {
  const Extent3 e{150, 133, 140};
  const FrameVolume vol = corner_blob(Format::Raw, e);
  const Scene scene = make_scene(e, {}, transfer_preset("vorticity"), {});
  const EmptySpace empty(scene, vol);
  REQUIRE(empty.any());
  for (uint32_t l = 0; l < kEmptyLevels; ++l) CHECK(empty.empty_bricks(l) > 0);
  std::mt19937 rng(5);
  for (int n = 0; n < 200000; ++n) {
    const int32_t i = int32_t(rng() % e.x), j = int32_t(rng() % e.y), k = int32_t(rng() % e.z);
    const int level = empty.coarsest_empty(i, j, k);
    if (level < 0) continue;
    // Every texel of the level's brick lies in empty bricks of the finest level.
    const int32_t b = 1 << kBrickShift[size_t(level)];
    const int32_t i2 = std::min(int32_t(e.x) - 1, (i / b) * b + int32_t(rng() % uint32_t(b)));
    const int32_t j2 = std::min(int32_t(e.y) - 1, (j / b) * b + int32_t(rng() % uint32_t(b)));
    const int32_t k2 = std::min(int32_t(e.z) - 1, (k / b) * b + int32_t(rng() % uint32_t(b)));
    REQUIRE(empty.coarsest_empty(i2, j2, k2) >= 0);
  }
}

TEST_CASE("an empty cube holds only empty bricks, and grown by a brick it would not", "[reference][empty_space]") {
  const Extent3 e{150, 133, 140};
  const FrameVolume vol = corner_blob(Format::Raw, e);
  const Scene scene = make_scene(e, {}, transfer_preset("vorticity"), {});
  const EmptySpace empty(scene, vol);
  const int32_t size[3] = {int32_t(e.x), int32_t(e.y), int32_t(e.z)};
  const int32_t b1 = 1 << kBrickShift[1];
  // Whether every finest brick with a texel in [lo, hi) (clamped to the texture) is empty.
  const auto all_empty = [&](const std::array<int32_t, 3>& lo, const std::array<int32_t, 3>& hi) {
    for (int32_t k = std::max(0, lo[2]); k < std::min(size[2], hi[2]); k += 4)
      for (int32_t j = std::max(0, lo[1]); j < std::min(size[1], hi[1]); j += 4)
        for (int32_t i = std::max(0, lo[0]); i < std::min(size[0], hi[0]); i += 4)
          if (empty.coarsest_empty(i, j, k) < 0) return false;
    return true;
  };
  std::mt19937 rng(7);
  int cubes = 0, wide = 0;
  for (int n = 0; n < 3000; ++n) {
    const int32_t i = int32_t(rng() % e.x), j = int32_t(rng() % e.y), k = int32_t(rng() % e.z);
    if (empty.coarsest_empty(i, j, k) < 1) continue;
    const TexelBox c = empty.empty_cube(1, i, j, k);
    std::array<int32_t, 3> lo = c.first, hi{};
    bool clipped = false;
    for (size_t a = 0; a < 3; ++a) {
      hi[a] = c.first[a] + c.edge[a];
      REQUIRE(lo[a] >= -b1);
      REQUIRE(hi[a] <= size[a] + b1);
      REQUIRE(lo[a] <= (std::array{i, j, k}[a] / b1) * b1);  // holds the sample's brick
      REQUIRE(hi[a] >= (std::array{i, j, k}[a] / b1 + 1) * b1);
      clipped = clipped || lo[a] == -b1 || hi[a] == size[a] + b1;
    }
    INFO("texel " << i << " " << j << " " << k << ": cube from " << lo[0] << " " << lo[1] << " " << lo[2] << " to "
                  << hi[0] << " " << hi[1] << " " << hi[2]);
    REQUIRE(all_empty(lo, hi));
    ++cubes;
    wide += c.edge[0] > 3 * b1;
    if (clipped) continue;
    for (size_t a = 0; a < 3; ++a) lo[a] -= b1, hi[a] += b1;
    CHECK_FALSE(all_empty(lo, hi));  // the distance is exact: one brick more meets a brick that is not empty
  }
  CHECK(cubes > 1000);
  CHECK(wide > 100);
}

TEST_CASE("frames that jump through every brick level equal those without skipping", "[reference][empty_space]") {
  const Extent3 e{150, 133, 140};
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    const FrameVolume blob = corner_blob(f, e), blobs = two_blobs(f, {160, 160, 160});
    // The last view looks along the diagonal through both blobs of the second volume.
    const std::array<double, 3> rotations[] = {{0, 0, 0}, {20, 30, 0}, {-61, 117, 205}, {35.26, 45, 0}};
    std::array<uint64_t, kEmptyLevels> jumps{};  // over the views: every level jumps in one at least
    for (const auto& rot : rotations) {
      const FrameVolume& vol = rot[0] == 35.26 ? blobs : blob;
      SceneParams p;
      p.rotation_deg = rot;
      p.width = 64;
      p.height = 56;
      const Scene scene = make_scene(vol.extent, {}, transfer_preset("vorticity"), p);
      INFO(to_string(f) << " " << scene.to_string());
      const auto all = render_frame(scene, vol, {SliceRangeMethod::All, false});
      RenderStats stats;
      const auto skipped = render_frame(scene, vol, {SliceRangeMethod::Analytic, true, &stats});
      size_t visible = 0;
      for (size_t i = 3; i < all.size(); i += 4) visible += all[i] != 0;
      CHECK(visible > (&vol == &blobs ? 40u : 100u));
      CHECK(skipped == all);
      for (uint32_t l = 0; l < kEmptyLevels; ++l) jumps[l] += stats.jumps[l];
      CHECK(stats.samples_filtered + stats.jumps[0] + stats.jumps[1] + stats.jumps[2] == stats.samples_tested);
      RenderStats none;
      render_frame(scene, vol, {SliceRangeMethod::Analytic, false, &none});
      CHECK(none.samples_filtered == none.samples_tested);
      CHECK(stats.samples_tested < none.samples_tested / 2);  // the jumps pass over most of the empty slices
    }
    for (uint32_t l = 0; l < kEmptyLevels; ++l) CHECK(jumps[l] > 0);
  }
}

TEST_CASE("a tile's occupied slices hold every sample whose first taps are in a brick that is not empty",
          "[reference][empty_space]") {
  const Extent3 e{150, 133, 140};
  for (Format f : {Format::Raw, Format::PVTC}) {
    const FrameVolume vol = corner_blob(f, e);
    const std::array<double, 3> rotations[] = {{0, 0, 0}, {0, 1e-4, 0}, {90, 0, 1e-5}, {20, 30, 0}, {-61, 117, 205}};
    for (const auto& rot : rotations) {
      SceneParams p;
      p.rotation_deg = rot;
      p.width = 64;
      p.height = 56;
      const Scene scene = make_scene(e, {}, transfer_preset("vorticity"), p);
      const SliceGeometry g = slice_geometry(scene);
      const EmptySpace empty(scene, vol);
      const SampleFetch fetch(scene, vol);
      const OccupiedSlices occupied(empty, g, BrickRay::Frame(g, fetch.texel_scale(f)), scene.width, scene.height);
      uint64_t visible = 0, clipped = 0;
      for (uint32_t py = 0; py < scene.height; ++py)
        for (uint32_t px = 0; px < scene.width; ++px) {
          const SliceRange r = occupied.at(px, py);
          for (uint32_t k = 0; k < g.slices.size(); ++k) {
            const Vec3f v = volume_coordinate(g.slices[k], g.du, g.dv, px, py);
            if (!inside_volume(v)) continue;
            const bool in = k >= r.first && k < r.last;
            clipped += !in;
            const SampleTaps t = fetch.taps(f, v);
            if (empty.coarsest_empty(t.x.i0, t.y.i0, t.z.i0) >= 0) continue;
            ++visible;
            INFO(to_string(f) << " rotation " << rot[0] << " " << rot[1] << " " << rot[2] << ", pixel " << px << " "
                              << py << ", slice " << k << ", tile's slices " << r.first << ".." << r.last);
            REQUIRE(in);
          }
        }
      CHECK(visible > 1000);
      CHECK(clipped > visible);  // and it leaves out much of the empty space
    }
  }
}

TEST_CASE("the one-channel brick ranges (SIMD where built) equal the two-channel scalar ones",
          "[reference][empty_space]") {
  // The same voxels as channel 0 of a two-channel texel array take the scalar loop: the model.
  std::mt19937 rng(11);
  for (uint32_t width : {1u, 4u, 5u, 16u, 17u, 20u, 21u, 33u, 64u, 65u, 67u, 150u}) {
    const Extent3 e{width, 9, 6};
    std::vector<uint8_t> one(e.voxels()), two(e.voxels() * 2);
    // Runs of three voxels along x near a random level, so that bricks' ranges are narrow and both ends matter
    // against a transfer function that is visible in [100, 110] only.
    std::vector<uint8_t> level(width / 3 + 1);  // along x only: a brick's range spans y and z too
    for (auto& l : level) l = uint8_t(rng() % 240);
    for (size_t i = 0; i < one.size(); ++i) {
      one[i] = uint8_t(level[(i % width) / 3] + rng() % 4);
      two[2 * i] = one[i];
      two[2 * i + 1] = uint8_t(rng());
    }
    Scene scene = make_scene(e, {}, transfer_preset("vorticity"), {});
    for (uint32_t i = 0; i < kTransferTableSize; ++i) scene.transfer[i] = {0, 0, 0, 0};
    for (uint32_t i = 100 * kTransferTableSize / 256; i <= 110 * kTransferTableSize / 256; ++i)
      scene.transfer[i] = {255, 255, 255, 255};
    const EmptySpace a(scene, FrameTexels{Format::Raw, e, e, 1, one.data()});
    const EmptySpace b(scene, FrameTexels{Format::Raw, e, e, 2, two.data()});
    INFO("width " << width);
    if (width > 4) CHECK(a.empty_bricks(0) > 0);
    for (uint32_t l = 0; l < kEmptyLevels; ++l) CHECK(a.empty_table(l) == b.empty_table(l));
  }
}
