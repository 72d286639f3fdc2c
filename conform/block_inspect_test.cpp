#include <catch2/catch.hpp>

#include <cmath>

#include "codec/group_codec.h"
#include "codec/palette.h"
#include "conform/block_inspect.h"
#include "conform/block_map.h"
#include "container/container.h"
#include "tests/support/temp_dir.h"

namespace pvtc::conform {
namespace {

// 10×9×3 voxels (x and y not multiples of 4), 5 steps (the second group pads one step): a smooth ramp plus
// a sharp feature in one block, so that block is the worst.
Animation small_animation() {
  Animation a;
  a.extent = {10, 9, 3};
  for (uint32_t t = 0; t < 5; ++t) {
    std::vector<uint8_t> v(a.extent.voxels());
    for (uint32_t z = 0; z < 3; ++z)
      for (uint32_t y = 0; y < 9; ++y)
        for (uint32_t x = 0; x < 10; ++x) {
          int value = int(x * 11 + y * 7 + z * 13 + t * 9);
          if (z == 1 && x >= 4 && x < 8 && y < 4) value = ((x + y + t) % 2) ? 250 : 3;  // a checkerboard
          v[a.extent.index(x, y, z)] = uint8_t(value);
        }
    a.steps.push_back(v);
  }
  return a;
}

std::filesystem::path write_container(const std::filesystem::path& path, const Animation& a, Format f,
                                      DecodeProfile profile) {
  ContainerHeader h;
  h.format = f;
  h.layout = Layout::BlockArray;
  h.extent = a.extent;
  h.steps = a.step_count();
  h.encoding.format = f;
  h.encoding.quality = Quality::Fast;
  h.encoding.profile = profile;
  ContainerWriter w(path, h);
  for (uint32_t g = 0; g < group_count(f, h.steps); ++g) {
    std::vector<std::span<const uint8_t>> steps;
    for (uint32_t c = 0; c < 3; ++c) steps.push_back(a.step(group_step(f, g, c, h.steps)));
    w.add_group(encode_group(h.encoding, a.extent, steps));
  }
  w.commit();
  return path;
}

}  // namespace

TEST_CASE("block debugger values equal decode_group and bc1_palette", "[conform][block]") {
  const Animation a = small_animation();
  test::TempDir dir;
  for (Format f : {Format::PVTC, Format::EPVTC}) {
    const ContainerReader r = ContainerReader::open(write_container(dir / "a.pvtc", a, f, DecodeProfile::Llvmpipe));
    for (DecodeProfile p : {DecodeProfile::Ideal, DecodeProfile::Llvmpipe, DecodeProfile::Nvidia}) {
      for (uint32_t g = 0; g < r.group_count(); ++g) {
        const std::vector<uint8_t> payload = r.read_group(g);
        DecodeOptions opt;
        opt.profile = p;
        const auto decoded = decode_group(f, a.extent, payload, opt);
        opt.apply_ccc = false;
        const auto plain = decode_group(f, a.extent, payload, opt);
        for (uint32_t z = 0; z < 3; ++z)
          for (uint32_t by = 0; by < 3; ++by)
            for (uint32_t bx = 0; bx < 3; ++bx) {
              const BlockInspection b =
                  inspect_block(f, a.extent, a.step_count(), payload, {g, bx, by, z}, p, CccFormula::Exact, &a);
              REQUIRE(b.bytes.size() == format_info(f).block_bytes);
              for (size_t i = 0; i < std::size(kProfiles); ++i)
                CHECK(b.palettes[i] == bc1_palette(b.e0.word, b.e1.word, kProfiles[i].profile, f == Format::EPVTC));
              CHECK(b.ccc_codes.has_value() == (f == Format::EPVTC));
              REQUIRE(b.steps.size() == 3);
              for (const BlockStep& s : b.steps) {
                CHECK(s.padding == (g * 3 + s.channel >= 5));
                for (int i = 0; i < 16; ++i) {
                  const uint32_t x = bx * 4 + i % 4, y = by * 4 + i / 4;
                  if (!b.inside[i]) {
                    CHECK((x >= a.extent.x || y >= a.extent.y));
                    continue;
                  }
                  const uint64_t v = a.extent.index(x, y, z);
                  CHECK(s.corrected[i] == decoded[s.channel][v]);
                  CHECK(s.decoded[i] == plain[s.channel][v]);
                  CHECK((*s.original)[i] == a.steps[s.step][v]);
                  // The decoded value is the palette entry the index names (the chosen profile's palette).
                  const Rgba8 e = b.palettes[size_t(p)][b.indices[i]];
                  CHECK(s.decoded[i] == (s.channel == 0 ? e.r : s.channel == 1 ? e.g : e.b));
                }
              }
            }
      }
    }
  }
}

TEST_CASE("block debugger rejects blocks outside the group", "[conform][block]") {
  const Animation a = small_animation();
  const auto payload = std::vector<uint8_t>(*group_bytes(Format::PVTC, a.extent));
  CHECK_THROWS(
      inspect_block(Format::PVTC, a.extent, 5, payload, {0, 3, 0, 0}, DecodeProfile::Ideal, CccFormula::Exact));
  CHECK_THROWS(
      inspect_block(Format::PVTC, a.extent, 5, payload, {0, 0, 0, 3}, DecodeProfile::Ideal, CccFormula::Exact));
  CHECK_THROWS(
      inspect_block(Format::PVTC, a.extent, 5, payload, {2, 0, 0, 0}, DecodeProfile::Ideal, CccFormula::Exact));
  CHECK_THROWS(inspect_block(Format::Raw, a.extent, 5, payload, {0, 0, 0, 0}, DecodeProfile::Ideal, CccFormula::Exact));
}

TEST_CASE("block map ranks the really worst block first", "[conform][blockmap]") {
  const Animation a = small_animation();
  EncodeOptions eo;
  eo.quality = Quality::Fast;
  std::vector<std::span<const uint8_t>> steps{a.step(0), a.step(1), a.step(2)};
  const auto decoded = decode_group(Format::PVTC, a.extent, encode_group(eo, a.extent, steps), {});
  const uint32_t z = worst_slice(a.extent, a.step(1), decoded[1]);
  const SliceBlockMap m = slice_block_map(a.extent, a.step(1), decoded[1], z);
  REQUIRE(m.errors.blocks_x == 3);
  REQUIRE(m.errors.blocks_y == 3);
  const auto worst = compare::worst_blocks(m.errors, 9);
  REQUIRE(!worst.empty());
  // Brute force over every block of every slice: none has a larger max |error| than the first listed.
  int brute_max = 0;
  uint32_t brute_z = 0;
  for (uint32_t k = 0; k < 3; ++k)
    for (uint32_t y = 0; y < 9; ++y)
      for (uint32_t x = 0; x < 10; ++x) {
        const uint64_t v = a.extent.index(x, y, k);
        const int e = std::abs(int(a.steps[1][v]) - int(decoded[1][v]));
        if (e > brute_max) brute_max = e, brute_z = k;
      }
  CHECK(z == brute_z);
  CHECK(worst[0].max == brute_max);
  int block_max = 0;
  const uint32_t wx = uint32_t(worst[0].bx) * 4, wy = uint32_t(worst[0].by) * 4;
  for (uint32_t y = wy; y < std::min(9u, wy + 4); ++y)
    for (uint32_t x = wx; x < std::min(10u, wx + 4); ++x) {
      const uint64_t v = a.extent.index(x, y, z);
      block_max = std::max(block_max, std::abs(int(a.steps[1][v]) - int(decoded[1][v])));
    }
  CHECK(block_max == brute_max);
  for (size_t i = 1; i < worst.size(); ++i) CHECK(worst[i].max <= worst[0].max);
}

}  // namespace pvtc::conform
