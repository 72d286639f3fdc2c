// SPEC §5 / issue 8: every byte of a container lies under some checksum, so flipping any single byte
// of a file is detected, by the reader and by verify.
#include <catch2/catch.hpp>

#include "container/container.h"
#include "container/forge_test.h"
#include "container/verify.h"
#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;

namespace {

bool reader_detects(const std::filesystem::path& path) {
  try {
    ContainerReader r = ContainerReader::open(path);
    for (uint32_t g = 0; g < r.group_count(); ++g) r.read_group(g);
  } catch (const FileError&) {
    return true;
  }
  return false;
}

void check_every_flip(const test::TempDir& dir, const std::filesystem::path& original) {
  auto file = test::read_bytes(original);
  REQUIRE(verify_container(original).status == VerifyReport::Status::Ok);
  auto path = dir / "flipped.pvtc";
  size_t missed_reader = 0, missed_verify = 0;
  for (uint8_t mask : {uint8_t(0x01), uint8_t(0x80), uint8_t(0xFF)}) {
    for (size_t i = 0; i < file.size(); ++i) {
      auto bad = file;
      bad[i] ^= mask;
      test::write_bytes(path, bad);
      if (!reader_detects(path)) ++missed_reader, UNSCOPED_INFO("reader missed byte " << i << " ^ " << int(mask));
      if (verify_container(path).status == VerifyReport::Status::Ok)
        ++missed_verify, UNSCOPED_INFO("verify missed byte " << i << " ^ " << int(mask));
    }
  }
  CHECK(missed_reader == 0);
  CHECK(missed_verify == 0);
}

}  // namespace

TEST_CASE("every single-byte flip of an LZO container is detected", "[container][checksum]") {
  test::TempDir dir;
  EncodeOptions o;
  o.format = Format::Raw;
  write_animation(dir / "lzo.pvtc", test::small_animation({5, 4, 3}, 4), o, Stage1::Lzo1x1);
  check_every_flip(dir, dir / "lzo.pvtc");
}

TEST_CASE("every single-byte flip of an uncompressed block-format container is detected", "[container][checksum]") {
  test::TempDir dir;
  ContainerHeader h;
  h.format = Format::PVTC;
  h.layout = Layout::BlockArray;
  h.extent = {5, 4, 2};
  h.steps = 4;  // two groups, the second padded
  h.encoding.format = Format::PVTC;
  uint64_t size = *group_bytes(h.format, h.extent);
  write_container(dir / "pvtc.pvtc", h, [&](uint32_t g) { return std::vector<uint8_t>(size, uint8_t(0x30 + g)); });
  check_every_flip(dir, dir / "pvtc.pvtc");
}
