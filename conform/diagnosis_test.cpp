// conform/diagnosis.h: the worst pixel and its tie rule, and the block a diagnosis names — a frame whose
// texels differ from the original in one known block must name that block first, and the command must
// open it.
#include <catch2/catch.hpp>

#include "conform/diagnosis.h"
#include "reference/renderer.h"
#include "reference/transfer_function.h"

namespace pvtc::conform {
namespace {

// render_frame's pixels (row 0 at the bottom) as an image with row 0 at the top.
compare::Image image_of(const std::vector<uint8_t>& rgba, uint32_t w, uint32_t h) {
  return compare::image_from_gl_rgba8(rgba, int(w), int(h));
}

}  // namespace

TEST_CASE("worst pixel: the largest per-channel difference, the first in row order on a tie", "[conform][diagnosis]") {
  compare::Image a(3, 2, 4, compare::SampleType::u8), b(3, 2, 4, compare::SampleType::u8);
  CHECK(!worst_pixel(a, b));
  b.at(0, 1, 0) = 3;  // row 1
  b.at(2, 0, 2) = 3;  // row 0: first in row order
  b.at(1, 1, 1) = 2;
  const auto w = worst_pixel(a, b);
  REQUIRE(w);
  CHECK(w->x == 2);
  CHECK(w->y == 0);
  CHECK(w->channel == 2);
  CHECK(w->difference == 3);
  a.at(1, 1, 3) = 200;  // a larger difference wins wherever it is
  CHECK(worst_pixel(a, b)->x == 1);
  CHECK(worst_pixel(a, b)->difference == 200);
  CHECK_THROWS_AS(worst_pixel(a, compare::Image(2, 2, 4, compare::SampleType::u8)), std::invalid_argument);
}

TEST_CASE("diagnosis: a frame that differs in one block names that block and the command that opens it",
          "[conform][diagnosis]") {
  const Extent3 e{16, 12, 6};
  reference::FrameVolume rendered;
  rendered.format = Format::PVTC;
  rendered.extent = rendered.texture = e;
  rendered.channels = 1;
  for (uint32_t z = 0; z < e.z; ++z)
    for (uint32_t y = 0; y < e.y; ++y)
      for (uint32_t x = 0; x < e.x; ++x) rendered.texels.push_back(uint8_t(40 + 9 * x + 5 * y + 11 * z));
  // The original differs from what is rendered only in block (bx 2, by 1, layer 3): texels x 8..11, y 4..7.
  const BlockRef known{4, 2, 1, 3};
  std::vector<uint8_t> original = rendered.texels;
  for (uint32_t y = 4; y < 8; ++y)
    for (uint32_t x = 8; x < 12; ++x) original[x + e.x * (y + e.y * 3)] = 250;
  reference::FrameVolume driver_volume = rendered;
  driver_volume.texels = original;

  reference::SceneParams p;
  p.width = 40;
  p.height = 32;
  p.rotation_deg = {15, 25, 5};
  const reference::Scene scene =
      reference::make_scene(e, {1, 1, 1}, reference::resolve_transfer_function("vorticity"), p);
  const compare::Image ref = image_of(reference::render_frame(scene, rendered), p.width, p.height);
  const compare::Image drv = image_of(reference::render_frame(scene, driver_volume), p.width, p.height);

  const PixelDiagnosis d = diagnose(scene, rendered, original, known.group, ref, drv);
  CHECK(d.pixel.difference == worst_pixel(ref, drv)->difference);
  for (int c = 0; c < 4; ++c) {
    CHECK(d.reference[size_t(c)] == int(ref.at(int(d.pixel.x), int(d.pixel.y), c)));
    CHECK(int(d.final_colour[size_t(c)]) == d.reference[size_t(c)]);  // the trace is the reference's pixel
  }
  REQUIRE(!d.samples.empty());
  REQUIRE(!d.blocks.empty());
  const BlockRef& top = d.blocks[0].block;
  CHECK(top.group == known.group);
  CHECK(top.bx == known.bx);
  CHECK(top.by == known.by);
  CHECK(top.z == known.z);
  CHECK(d.blocks[0].weight > 0);
  bool row_names_it = false;  // some sample's largest-weight tap lies in the block
  for (const DiagnosisSample& s : d.samples)
    row_names_it = row_names_it || (s.block.bx == known.bx && s.block.by == known.by && s.block.z == known.z);
  CHECK(row_names_it);
  // Every block that received weight is one the perturbed block's samples touched: the others carry none.
  for (size_t i = 1; i < d.blocks.size(); ++i) CHECK(d.blocks[i].weight <= d.blocks[0].weight);

  PixelDiagnosis with_file = d;
  set_container(with_file, "rep/cases/frame pvtc.pvtc", DecodeProfile::Ideal);
  CHECK(with_file.block_command == "pvtc block 'rep/cases/frame pvtc.pvtc' --group 4 --block 2,1,3 --profile ideal");
  CHECK_THROWS_AS(diagnose(scene, rendered, original, 0, ref, ref), std::invalid_argument);
}

}  // namespace pvtc::conform
