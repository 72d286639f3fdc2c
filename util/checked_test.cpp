#include <catch2/catch.hpp>

#include "util/checked.h"
#include "util/endian.h"

using namespace pvtc;

TEST_CASE("checked_product detects overflow", "[util]") {
  CHECK(checked_product(4, 5, 6) == 120u);
  CHECK_FALSE(checked_product(1ull << 32, 1ull << 32).has_value());
  CHECK_FALSE(checked_product(65536, 65536, 65536, 65536, 2).has_value());
  CHECK_FALSE(checked_add(~0ull, 1).has_value());
}

TEST_CASE("little-endian fields round-trip whatever the host", "[util]") {
  uint8_t b[8];
  store_le32(b, 0x11223344u);
  CHECK(b[0] == 0x44);
  CHECK(b[3] == 0x11);
  CHECK(load_le32(b) == 0x11223344u);
  store_le_f64(b, -1.5);
  CHECK(load_le_f64(b) == -1.5);
  store_le16(b, 0xBEEF);
  CHECK(load_le16(b) == 0xBEEF);
}
