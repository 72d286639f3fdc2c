// The range's origin in the header's flags (bits 1-2): a range from the data keeps a file at version 1 and
// its bytes; given or metadata ranges make version 2, read back as written, carried through parts.
#include <catch2/catch.hpp>

#include "container/container.h"
#include "container/forge_test.h"
#include "container/header_bytes.h"
#include "container/json_report.h"
#include "container/layout.h"
#include "container/part.h"
#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/endian.h"

using namespace pvtc;
namespace cl = pvtc::container_layout;

namespace {

Animation animation(uint32_t steps) { return test::small_animation({11, 7, 5}, steps); }

StepSource source_of(const Animation& a) {
  return {a.extent, a.spacing, a.range, a.step_count(), [&a](uint32_t t) { return a.steps.at(t); }};
}

}  // namespace

TEST_CASE("a range from the data writes version 1 and the bytes write_animation writes", "[container]") {
  test::TempDir dir;
  const Animation a = animation(5);
  for (Format f : {Format::Raw, Format::PVTC, Format::EPVTC}) {
    for (bool even : {false, true}) {
      INFO(to_string(f) << (even ? ", even precision" : ""));
      EncodeOptions opt;
      opt.format = f;
      opt.even_precision = even;
      write_animation(dir / "whole.pvtc", a, opt, Stage1::Lzo1x1);
      write_stream(dir / "data.pvtc", source_of(a), opt, Stage1::Lzo1x1, RangeOrigin::Data);
      const std::vector<uint8_t> bytes = test::read_bytes(dir / "data.pvtc");
      CHECK(bytes == test::read_bytes(dir / "whole.pvtc"));
      CHECK(load_le16(bytes.data() + cl::kVersionAt) == 1);
      CHECK(bytes[cl::kFlagsAt] == (even ? 1 : 0));  // bits 1-7 zero, as every version-1 file has them
      CHECK(ContainerReader::open(dir / "data.pvtc").header().range_origin == RangeOrigin::Data);
    }
  }
}

TEST_CASE("a given or metadata range is recorded in flags bits 1-2 of a version-2 file", "[container]") {
  test::TempDir dir;
  const Animation a = animation(4);
  EncodeOptions opt;
  opt.format = Format::PVTC;
  opt.even_precision = true;
  write_stream(dir / "data.pvtc", source_of(a), opt, Stage1::None);
  const std::vector<uint8_t> data = test::read_bytes(dir / "data.pvtc");
  for (auto [origin, bits] : {std::pair{RangeOrigin::Given, 0x02}, std::pair{RangeOrigin::Metadata, 0x04}}) {
    INFO(to_string(origin));
    write_stream(dir / "o.pvtc", source_of(a), opt, Stage1::None, origin);
    const std::vector<uint8_t> bytes = test::read_bytes(dir / "o.pvtc");
    CHECK(load_le16(bytes.data() + cl::kVersionAt) == 2);
    CHECK(bytes[cl::kFlagsAt] == (bits | cl::kFlagEvenPrecision));
    ContainerReader r = ContainerReader::open(dir / "o.pvtc");
    CHECK(r.header().range_origin == origin);
    CHECK(r.header().encoding.even_precision);
    CHECK(info_json(r, "o.pvtc").find("\"origin\": \"" + std::string(to_string(origin)) + "\"") != std::string::npos);
    // Only the version, the flags and the header checksum differ: the groups are the same.
    REQUIRE(bytes.size() == data.size());
    for (size_t i = 0; i < bytes.size(); ++i)
      if (i != cl::kVersionAt && i != cl::kFlagsAt && (i < cl::kHeaderChecksumAt || i >= cl::kHeaderBytes))
        CHECK(bytes[i] == data[i]);
  }
  ContainerHeader h = header_for(source_of(a), opt, Stage1::None, RangeOrigin::Given);
  CHECK(cl::required_version(h) == 2);
  h.range_origin = RangeOrigin::Data;
  CHECK(cl::required_version(h) == 1);
}

TEST_CASE("parts carry the range's origin into the merged container, and refuse to mix origins", "[container]") {
  test::TempDir dir;
  const Animation a = animation(9);
  EncodeOptions opt;
  opt.format = Format::EPVTC;
  const std::string id = "v.nc, 10 bytes in 1 file";
  write_stream(dir / "one.pvtc", source_of(a), opt, Stage1::Lzo1x1, RangeOrigin::Metadata);
  write_part(dir / "1.part", source_of(a), opt, Stage1::Lzo1x1, RangeOrigin::Metadata, {1, 2}, id);
  write_part(dir / "2.part", source_of(a), opt, Stage1::Lzo1x1, RangeOrigin::Metadata, {2, 2}, id);
  CHECK(read_part_info(dir / "1.part").header.range_origin == RangeOrigin::Metadata);
  merge_parts({dir / "2.part", dir / "1.part"}, dir / "merged.pvtc");
  CHECK(test::read_bytes(dir / "merged.pvtc") == test::read_bytes(dir / "one.pvtc"));
  write_part(dir / "2d.part", source_of(a), opt, Stage1::Lzo1x1, RangeOrigin::Data, {2, 2}, id);
  CHECK_THROWS_WITH(merge_parts({dir / "1.part", dir / "2d.part"}, dir / "mixed.pvtc"),
                    Catch::Matchers::Contains("2d.part"));
  CHECK_FALSE(std::filesystem::exists(dir / "mixed.pvtc"));
}
