#include <catch2/catch.hpp>

#include <numeric>
#include <vector>

#include "codec/vtc_layout.h"

using namespace pvtc;

namespace {
// A payload whose block i holds the bytes of i, so every block can be told apart after a permutation.
std::vector<uint8_t> labelled_blocks(Format f, Extent3 e) {
  const size_t b = format_info(f).block_bytes;
  std::vector<uint8_t> out(*group_bytes(f, e));
  for (size_t i = 0; i < out.size() / b; ++i)
    for (size_t k = 0; k < b; ++k) out[i * b + k] = uint8_t((i >> (8 * (k % 4))) & 0xff);
  return out;
}
uint32_t label_at(std::span<const uint8_t> p, size_t block, size_t b) {
  return p[block * b] | p[block * b + 1] << 8 | p[block * b + 2] << 16 | uint32_t(p[block * b + 3]) << 24;
}
}  // namespace

TEST_CASE("VTC order of a small group, worked out by hand", "[codec][vtc]") {
  // 8×4×6: 2×1 blocks per layer, 6 layers = one brick layer of depth 4, then one of depth 2.
  const Extent3 e{8, 4, 6};
  const auto array = labelled_blocks(Format::PVTC, e);
  std::vector<uint8_t> vtc(array.size());
  block_array_to_vtc(Format::PVTC, e, array, vtc);
  // Array block index = z * 2 + bx. VTC: brick (bx 0, layers 0-3), brick (bx 1, layers 0-3),
  // brick (bx 0, layers 4-5), brick (bx 1, layers 4-5).
  const uint32_t expected[] = {0, 2, 4, 6, 1, 3, 5, 7, 8, 10, 9, 11};
  for (size_t v = 0; v < std::size(expected); ++v) CHECK(label_at(vtc, v, 8) == expected[v]);
  CHECK(vtc_block_index(Format::PVTC, e, 1, 0, 2) == 6);
  CHECK(vtc_block_index(Format::PVTC, e, 0, 0, 5) == 9);
  CHECK(vtc_block_index(Format::PVTC, e, 1, 0, 4) == 10);
}

TEST_CASE("VTC brick depths for every remainder", "[codec][vtc]") {
  CHECK(vtc_brick_depth(0, 4) == 4);
  CHECK(vtc_brick_depth(0, 3) == 3);
  CHECK(vtc_brick_depth(4, 5) == 1);
  CHECK(vtc_brick_depth(8, 11) == 3);
  CHECK(vtc_brick_depth(0, 129) == 4);
}

TEST_CASE("VTC re-tiling is a permutation that round-trips, for odd sizes and both block formats", "[codec][vtc]") {
  for (Format f : {Format::PVTC, Format::EPVTC})
    for (Extent3 e : {Extent3{4, 4, 1}, Extent3{5, 7, 2}, Extent3{13, 9, 7}, Extent3{104, 129, 9}}) {
      CAPTURE(to_string(f), e.to_string());
      const size_t b = format_info(f).block_bytes;
      const auto array = labelled_blocks(f, e);
      std::vector<uint8_t> vtc(array.size()), back(array.size());
      block_array_to_vtc(f, e, array, vtc);
      vtc_to_block_array(f, e, vtc, back);
      CHECK(back == array);
      // vtc_block_index agrees with the bulk conversion everywhere.
      const uint32_t nx = blocks_x(f, e), ny = blocks_y(f, e);
      for (uint32_t z = 0; z < e.z; ++z)
        for (uint32_t by = 0; by < ny; ++by)
          for (uint32_t bx = 0; bx < nx; ++bx)
            REQUIRE(label_at(vtc, vtc_block_index(f, e, bx, by, z), b) == (uint64_t(z) * ny + by) * nx + bx);
    }
}

TEST_CASE("VTC re-tiling rejects raw groups and wrong sizes", "[codec][vtc]") {
  std::vector<uint8_t> a(8 * 4), b(8 * 4), short_one(8 * 3);
  const Extent3 e{8, 8, 1};
  CHECK_NOTHROW(block_array_to_vtc(Format::PVTC, e, a, b));
  CHECK_THROWS_AS(block_array_to_vtc(Format::PVTC, e, a, short_one), std::invalid_argument);
  CHECK_THROWS_AS(vtc_to_block_array(Format::Raw, e, a, b), std::invalid_argument);
  CHECK_THROWS_AS(vtc_block_index(Format::PVTC, e, 2, 0, 0), std::out_of_range);
}
