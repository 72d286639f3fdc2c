#include "reference/transfer_table.h"

#include <catch2/catch.hpp>

#include "reference/output_conversion.h"

using namespace pvtc::reference;

namespace {
TransferTable alpha_ramp() {
  TransferTable t{};
  for (uint32_t i = 0; i < kTransferTableSize; ++i) t[i] = {uint8_t(255 - i), uint8_t(i), 7, uint8_t(i)};
  return t;
}
}  // namespace

TEST_CASE("opacity correction: identity at ratio 1, fixed points 0 and 1, values by hand", "[tf]") {
  const TransferTable t = alpha_ramp();
  CHECK(opacity_correct(t, 1.0) == t);
  for (double ratio : {0.25, 0.5, 2.0, 3.7}) {
    const TransferTable c = opacity_correct(t, ratio);
    CHECK(c[0][3] == 0);
    CHECK(c[255][3] == 255);
    CHECK(c[77][0] == t[77][0]);  // colour untouched
  }
  CHECK(opacity_correct(t, 2.0)[128][3] == 192);  // 1 − (127/255)² = 0.75194 -> 191.7
  CHECK(opacity_correct(t, 0.5)[191][3] == 127);  // 1 − (64/255)^½ = 0.49903 -> 127.3
  // Thicker slabs are more opaque.
  const TransferTable a = opacity_correct(t, 0.5), b = opacity_correct(t, 2.0);
  for (uint32_t i = 0; i < kTransferTableSize; ++i) CHECK(a[i][3] <= b[i][3]);
  CHECK_THROWS(opacity_correct(t, 0.0));
}

TEST_CASE("premultiply: c·α/255 rounded", "[tf]") {
  TransferTable t{};
  t[0] = {255, 128, 0, 128};
  t[1] = {255, 255, 255, 255};
  const TransferTable p = premultiply(t);
  CHECK(p[0] == Texel{128, 64, 0, 128});  // 128.0 and 64.25
  CHECK(p[1] == t[1]);
  CHECK(p[2] == Texel{0, 0, 0, 0});
}

TEST_CASE("transfer_lookup of the 8-bit voxel values 0 and 255 returns the end entries", "[tf]") {
  const TransferTable t = alpha_ramp();
  CHECK(transfer_lookup(t, unorm8_to_float(0)) == t[0]);
  CHECK(transfer_lookup(t, unorm8_to_float(255)) == t[255]);
  for (uint32_t i = 0; i < kTransferTableSize; ++i) CHECK(transfer_lookup(t, (i + 0.5f) / 256) == t[i]);
}
