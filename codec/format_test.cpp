#include <catch2/catch.hpp>

#include "codec/format.h"

using namespace pvtc;

TEST_CASE("format table: names round-trip and facts match SPEC §2/§4", "[codec][format]") {
  for (const auto& info : kFormats) CHECK(parse_format(info.name) == info.format);
  CHECK_FALSE(parse_format("dxt5").has_value());
  CHECK(format_info(Format::PVTC).block_bytes == 8);
  CHECK(format_info(Format::EPVTC).block_bytes == 16);
  CHECK(format_info(Format::PVTC).steps_per_group == 3);
  CHECK(format_info(Format::Raw).steps_per_group == 1);
}

TEST_CASE("groups pad the last group with the last real step", "[codec][format]") {
  CHECK(group_count(Format::PVTC, 98) == 33);
  CHECK(group_count(Format::PVTC, 99) == 33);
  CHECK(group_count(Format::Raw, 98) == 98);
  CHECK(group_step(Format::PVTC, 32, 0, 98) == 96);
  CHECK(group_step(Format::PVTC, 32, 1, 98) == 97);
  CHECK(group_step(Format::PVTC, 32, 2, 98) == 97);
  CHECK(group_of_step(Format::PVTC, 97) == 32);
  CHECK(group_count(Format::PVTC, 0xffffffffu) == 0x55555555u);
  CHECK(channel_of_step(Format::PVTC, 97) == 1);
}

TEST_CASE("block formats pad x and y to whole blocks", "[codec][format]") {
  Extent3 e{104, 129, 129};
  CHECK(padded_extent(Format::PVTC, e) == Extent3{104, 132, 129});
  CHECK(padded_extent(Format::Raw, e) == e);
  CHECK(group_bytes(Format::PVTC, e) == uint64_t(26) * 33 * 129 * 8);
  CHECK(group_bytes(Format::EPVTC, e) == uint64_t(26) * 33 * 129 * 16);
  CHECK(group_bytes(Format::Raw, e) == uint64_t(104) * 129 * 129);
  CHECK_FALSE(group_bytes(Format::EPVTC, Extent3{0xffffffffu, 0xffffffffu, 0xffffffffu}).has_value());
}
