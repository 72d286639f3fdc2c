// ASTC containers (issue 26): version 2 written only for them, the last group padded with step T-1, and
// the groups' payloads those of the codec.
#include <catch2/catch.hpp>

#include "container/container.h"
#include "container/forge_test.h"
#include "container/header_bytes.h"
#include "container/layout.h"
#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/endian.h"

using namespace pvtc;
namespace cl = pvtc::container_layout;

namespace {
EncodeOptions options(Format f) {
  EncodeOptions o;
  o.format = f;
  o.quality = Quality::Fast;
  return o;
}
std::vector<std::span<const uint8_t>> spans(const Animation& a, std::initializer_list<uint32_t> steps) {
  std::vector<std::span<const uint8_t>> out;
  for (uint32_t t : steps) out.emplace_back(a.steps.at(t));
  return out;
}
}  // namespace

TEST_CASE("an astc container is version 2; the other formats stay version 1", "[container][astc]") {
  test::TempDir dir;
  const Animation a = test::small_animation({13, 7, 5}, 5);
  for (Format f :
       {Format::Raw, Format::PVTC, Format::EPVTC, Format::Astc5x5Rgba, Format::Astc4x4Rgb, Format::Astc3x3x3Rgba}) {
    CAPTURE(to_string(f));
    write_animation(dir / "a.pvtc", a, options(f), Stage1::Lzo1x1);
    const auto bytes = test::read_bytes(dir / "a.pvtc");
    CHECK(load_le16(bytes.data() + cl::kVersionAt) == (is_astc(f) ? 2 : 1));
    CHECK(bytes[cl::kFormatAt] == uint8_t(f));
    ContainerReader r = ContainerReader::open(dir / "a.pvtc");
    CHECK(r.header().format == f);
    CHECK(r.header().layout == (f == Format::Raw ? Layout::Linear : Layout::BlockArray));
    CHECK(r.group_count() == (5 + format_info(f).steps_per_group - 1) / format_info(f).steps_per_group);
  }
}

TEST_CASE("an astc container's groups are the codec's, the last padded with step T-1", "[container][astc]") {
  test::TempDir dir;
  const Animation a = test::small_animation({11, 9, 4}, 6);  // 6 steps: groups {0-3} and {4, 5, 5, 5}
  const EncodeOptions opt = options(Format::Astc5x5Rgba);
  write_animation(dir / "a.pvtc", a, opt, Stage1::None);
  ContainerReader r = ContainerReader::open(dir / "a.pvtc");
  REQUIRE(r.group_count() == 2);
  CHECK(r.read_group(0) == encode_group(opt, a.extent, spans(a, {0, 1, 2, 3})));
  CHECK(r.read_group(1) == encode_group(opt, a.extent, spans(a, {4, 5, 5, 5})));
  CHECK(describe_group(r.header(), 1) == "group 1 (steps 4-5)");
}

TEST_CASE("an astc header with the VTC brick layout is refused", "[container][astc]") {
  ContainerHeader h;
  h.format = h.encoding.format = Format::Astc6x6Rgb;
  h.layout = Layout::VtcBricks;
  h.extent = {8, 8, 8};
  h.steps = 3;
  CHECK(cl::header_problem(h) == "layout vtc does not fit format astc-6x6-rgb");
  h.layout = Layout::BlockArray;
  CHECK(cl::header_problem(h) == "");
}
