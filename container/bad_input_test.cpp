// Damaged and malicious files: each must give a FileError that names the file and the problem.
#include <catch2/catch.hpp>

#include "container/container.h"
#include "container/forge_test.h"
#include "container/header_bytes.h"
#include "container/stage1.h"
#include "container/verify.h"
#include "container/write.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;
namespace cl = pvtc::container_layout;

namespace {

EncodeOptions raw_options() {
  EncodeOptions o;
  o.format = Format::Raw;
  return o;
}

// A valid raw container of 4 groups with LZO1X-1, as bytes.
std::vector<uint8_t> valid_file(const test::TempDir& dir) {
  write_animation(dir / "valid.pvtc", test::small_animation({9, 6, 3}, 4), raw_options(), Stage1::Lzo1x1);
  return test::read_bytes(dir / "valid.pvtc");
}

// The message of the FileError that opening (and reading every group of) `bytes` gives, or "" if none.
std::string open_error(const test::TempDir& dir, const std::vector<uint8_t>& bytes) {
  auto path = dir / "bad.pvtc";
  test::write_bytes(path, bytes);
  try {
    ContainerReader r = ContainerReader::open(path);
    for (uint32_t g = 0; g < r.group_count(); ++g) r.read_group(g);
  } catch (const FileError& e) {
    CHECK(e.file() == path);
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("truncated files are FileErrors at every length", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  uint64_t index_end = cl::kHeaderBytes + 4 * cl::kEntryBytes + cl::kIndexChecksumBytes;
  for (uint64_t len : {uint64_t(0), uint64_t(3), uint64_t(4), uint64_t(50), cl::kHeaderBytes - 1, cl::kHeaderBytes,
                       index_end - 1, index_end, uint64_t(file.size() - 1)}) {
    CAPTURE(len);
    std::string err = open_error(dir, {file.begin(), file.begin() + long(len)});
    CHECK(contains(err, "bad.pvtc"));
    if (len < 4)
      CHECK(contains(err, "magic"));
    else
      CHECK(contains(err, "truncated"));
  }
}

TEST_CASE("wrong magic and wrong version", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  auto bad = file;
  bad[0] = 'X';
  CHECK(contains(open_error(dir, bad), "no \"PVTC\" magic"));
  bad = file;
  store_le16(bad.data() + cl::kVersionAt, cl::kMaxVersion + 1);
  CHECK(contains(open_error(dir, bad), "unsupported container format version " + std::to_string(cl::kMaxVersion + 1)));
  store_le16(bad.data() + cl::kVersionAt, 0);
  CHECK(contains(open_error(dir, bad), "unsupported container format version 0"));
}

TEST_CASE("unknown enum values are rejected even under a valid header checksum", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  struct Case {
    uint64_t at;
    uint8_t value;
    const char* message;
  };
  for (Case c :
       {Case{cl::kFormatAt, 200, "unknown format code 200"}, Case{cl::kLayoutAt, 9, "unknown layout code 9"},
        Case{cl::kStage1At, 3, "unknown stage-1 codec code 3"},
        Case{cl::kSourceTypeAt, 5, "unknown source voxel type code 5"},
        Case{cl::kQualityAt, 3, "unknown quality code 3"}, Case{cl::kProfileAt, 5, "unknown decode profile code 5"},
        Case{cl::kCccAt, 2, "unknown CCC formula"}, Case{cl::kFlagsAt, 2, "unknown flag bits"},
        Case{cl::kFlagsAt, 8, "unknown flag bits 8"}, Case{cl::kFlagsAt, 0x80, "unknown flag bits 128"},
        Case{cl::kLayoutAt, 1, "does not fit format raw"}}) {
    CAPTURE(c.message);
    auto bad = file;
    bad[c.at] = c.value;
    test::reseal_header(bad);
    CHECK(contains(open_error(dir, bad), c.message));
  }
}

TEST_CASE("the range's origin (flags bits 1-2) only in version 2, and only its three codes", "[container][bad-input]") {
  test::TempDir dir;
  auto bad = valid_file(dir);  // version 1, flags 0
  for (uint8_t flags : {0x02, 0x04, 0x06, 0x03}) {
    CAPTURE(int(flags));
    bad[cl::kFlagsAt] = flags;
    test::reseal_header(bad);
    CHECK(contains(open_error(dir, bad), "unknown flag bits " + std::to_string(flags) + " in a version-1 header"));
  }
  store_le16(bad.data() + cl::kVersionAt, 2);
  bad[cl::kFlagsAt] = 0x06;  // origin code 3
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "unknown range origin code 3"));
  bad[cl::kFlagsAt] = 0x0A;  // bit 3 beside origin "given"
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "unknown flag bits 10 in the header"));
  bad[cl::kFlagsAt] = 0x04;
  test::reseal_header(bad);
  CHECK(open_error(dir, bad).empty());
}

TEST_CASE("a format newer than the header's version is refused", "[container][bad-input]") {
  test::TempDir dir;
  auto bad = valid_file(dir);  // version 1
  bad[cl::kFormatAt] = uint8_t(Format::Astc5x5Rgba);
  bad[cl::kLayoutAt] = uint8_t(Layout::BlockArray);
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "format astc-5x5-rgba needs container format version 2, the header says 1"));
  bad[cl::kVersionAt] = 3;
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "unsupported container format version 3 (this build reads versions 1 to 2)"));
}

TEST_CASE("a damaged header or index fails its checksum", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  auto bad = file;
  bad[cl::kExtentAt] ^= 1;
  CHECK(contains(open_error(dir, bad), "header checksum mismatch"));
  bad = file;
  test::entry_at(bad, 2)[cl::kEntryChecksumAt] ^= 0x40;
  CHECK(contains(open_error(dir, bad), "group index checksum mismatch"));
}

TEST_CASE("sizes whose product overflows are rejected before any allocation", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  auto bad = file;
  for (int i = 0; i < 3; ++i) store_le32(bad.data() + cl::kExtentAt + 4 * i, 0xFFFFFFFFu);
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "overflows"));
  bad = file;
  for (int i = 0; i < 3; ++i) store_le32(bad.data() + cl::kExtentAt + 4 * i, 1u << 21);  // 2^63 voxels
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "overflows"));
  bad = file;
  store_le32(bad.data() + cl::kExtentAt, 0);
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "empty extent"));
  bad = file;  // a step count whose group count (and index) is far larger than the file
  store_le32(bad.data() + cl::kStepsAt, 0xFFFFFFFFu);
  store_le32(bad.data() + cl::kGroupCountAt, 0xFFFFFFFFu);
  test::reseal_header(bad);
  CHECK(contains(open_error(dir, bad), "truncated: the index of 4294967295 groups"));
}

// A header may describe a huge extent honestly; with LZO an index entry then claims gigabytes decoded from
// a few stored bytes, and read_group() allocated the decoded size before the decoder could object.
// (fuzz/regressions/container/lzo-decoded-size-beyond-expansion is the file this builds.)
TEST_CASE("a group that claims more decoded bytes than LZO1X can expand to is rejected at open",
          "[container][bad-input]") {
  test::TempDir dir;
  ContainerHeader h;
  h.format = h.encoding.format = Format::Raw;
  h.layout = Layout::Linear;
  h.stage1 = Stage1::Lzo1x1;
  h.extent = {1u << 20, 1u << 20, 16};  // 2^44 bytes, 16 TiB
  h.spacing = {1, 1, 1};
  h.steps = 1;
  const std::vector<uint8_t> stream = {0x11, 0, 0, 0, 0, 0, 0, 0};
  const uint64_t start = *cl::payload_start(1);
  std::vector<uint8_t> file(start + stream.size());
  auto head = cl::encode_header(h, file.size());
  std::copy(head.begin(), head.end(), file.begin());
  uint8_t* e = test::entry_at(file, 0);
  store_le64(e + cl::kEntryOffsetAt, start);
  store_le64(e + cl::kEntryStoredAt, stream.size());
  store_le64(e + cl::kEntryDecodedAt, h.extent.voxels());
  store_le64(e + cl::kEntryChecksumAt, cl::checksum(stream));
  std::copy(stream.begin(), stream.end(), file.begin() + long(start));
  test::reseal_index(file, 1);
  CHECK(contains(open_error(dir, file),
                 "group 0 (step 0): the index records 17592186044416 decoded bytes from 8 "
                 "stored bytes"));
}

TEST_CASE("all-zero groups, LZO1X's best case, stay within the expansion bound", "[container][bad-input]") {
  test::TempDir dir;
  Animation zeros;
  zeros.extent = {256, 256, 64};  // 4 MiB per step
  zeros.steps.assign(2, std::vector<uint8_t>(zeros.extent.voxels(), 0));
  for (Stage1 s : {Stage1::Lzo1x1, Stage1::Lzo1x999}) {
    write_animation(dir / "zeros.pvtc", zeros, raw_options(), s);
    ContainerReader r = ContainerReader::open(dir / "zeros.pvtc");
    CHECK(r.entry(0).decoded_size > 150 * r.entry(0).stored_size);  // 186x and 225x measured: near the bound
    CHECK(r.read_group(1) == zeros.steps[1]);
  }
}

TEST_CASE("index entries are checked against the file and the format", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  auto bad = file;  // an entry past the end of the file
  store_le64(test::entry_at(bad, 1) + cl::kEntryStoredAt, file.size());
  test::reseal_index(bad, 4);
  std::string err = open_error(dir, bad);
  CHECK(contains(err, "group 1 (step 1)"));
  CHECK(contains(err, "past the end of the file"));

  bad = file;  // offset + size wraps around 2^64
  store_le64(test::entry_at(bad, 3) + cl::kEntryOffsetAt, ~uint64_t(0) - 2);
  test::reseal_index(bad, 4);
  CHECK(contains(open_error(dir, bad), "past the end of the file"));

  bad = file;  // an entry pointing into the header
  store_le64(test::entry_at(bad, 0) + cl::kEntryOffsetAt, 8);
  test::reseal_index(bad, 4);
  CHECK(contains(open_error(dir, bad), "overlap the header or the index"));

  bad = file;  // two groups sharing bytes
  store_le64(test::entry_at(bad, 2) + cl::kEntryOffsetAt, load_le64(test::entry_at(bad, 1) + cl::kEntryOffsetAt));
  test::reseal_index(bad, 4);
  CHECK(contains(open_error(dir, bad), "instead of directly after the previous group's"));

  bad = file;  // a decoded size that is not the group size
  store_le64(test::entry_at(bad, 0) + cl::kEntryDecodedAt, 1u << 30);
  test::reseal_index(bad, 4);
  CHECK(contains(open_error(dir, bad), "decoded bytes where a raw group of 9x6x3 has 162"));

  bad = file;  // bytes appended
  bad.push_back(0);
  CHECK(contains(open_error(dir, bad), "1 bytes follow the end"));
}

TEST_CASE("a flipped payload byte fails the group checksum, naming group and steps", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  auto bad = file;
  uint64_t at = load_le64(test::entry_at(bad, 2) + cl::kEntryOffsetAt) + 1;
  bad[at] ^= 0x10;
  std::string err = open_error(dir, bad);
  CHECK(contains(err, "bad.pvtc: group 2 (step 2): checksum mismatch"));
  // The same when the group is mapped instead of read.
  const ContainerReader r = ContainerReader::open(dir / "bad.pvtc");
  CHECK_NOTHROW(r.load_group(1));
  try {
    r.load_group(2);
    FAIL("a damaged group was loaded");
  } catch (const FileError& e) {
    CHECK(contains(e.what(), "bad.pvtc: group 2 (step 2): checksum mismatch"));
  }
}

TEST_CASE("corrupt LZO streams under a valid checksum are caught by the safe decoder", "[container][bad-input]") {
  test::TempDir dir;
  Animation a = test::small_animation({9, 6, 3}, 3);
  EncodeOptions o = raw_options();
  std::vector<uint8_t> good = stage1_compress(Stage1::Lzo1x1, a.steps[1]);
  std::vector<uint8_t> short_payload(a.steps[1].begin(), a.steps[1].end() - 1);
  std::vector<uint8_t> long_payload = a.steps[1];
  long_payload.push_back(9);
  struct Case {
    const char* name;
    std::vector<uint8_t> stream;
    const char* message;
  };
  std::vector<Case> cases = {
      {"cut short", {good.begin(), good.end() - 1}, "corrupt LZO stream"},
      {"end marker missing", {good.begin(), good.end() - 3}, "corrupt LZO stream"},
      {"decodes to fewer bytes", stage1_compress(Stage1::Lzo1x1, short_payload), "decodes to 161 bytes"},
      {"decodes to more bytes", stage1_compress(Stage1::Lzo1x1, long_payload), "output overrun"},
      {"trailing garbage",
       [&] {
         auto s = good;
         s.push_back(0x55);
         return s;
       }(),
       "corrupt LZO stream"},
      {"empty", {}, "corrupt LZO stream"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    auto path = dir / "lzo.pvtc";
    {
      ContainerWriter w(path, header_for(a, o, Stage1::Lzo1x1));
      w.add_group(a.steps[0]);
      w.add_stored(c.stream, a.extent.voxels());  // the writer checksums these bytes: the checksum is valid
      w.add_group(a.steps[2]);
      w.commit();
    }
    ContainerReader r = ContainerReader::open(path);
    CHECK(r.read_group(0) == a.steps[0]);
    CHECK_NOTHROW(r.read_stored(1));
    try {
      r.read_group(1);
      FAIL("expected a FileError");
    } catch (const FileError& e) {
      CHECK(contains(e.what(), "lzo.pvtc: group 1 (step 1): "));
      CHECK(contains(e.what(), c.message));
    }
    VerifyReport v = verify_container(path);
    CHECK(v.status == VerifyReport::Status::Damaged);
    REQUIRE(v.problems.size() == 1);
    CHECK(v.problems[0].group == 1u);
  }
}

TEST_CASE("verify separates damaged containers from files that are not containers", "[container][bad-input]") {
  test::TempDir dir;
  auto file = valid_file(dir);
  CHECK(verify_container(dir / "valid.pvtc").status == VerifyReport::Status::Ok);
  CHECK(verify_container(dir / "missing.pvtc").status == VerifyReport::Status::NotContainer);
  test::write_bytes(dir / "text.pvtc", {'h', 'e', 'l', 'l', 'o'});
  CHECK(verify_container(dir / "text.pvtc").status == VerifyReport::Status::NotContainer);
  auto bad = file;  // two damaged groups: both reported
  bad[load_le64(test::entry_at(bad, 0) + cl::kEntryOffsetAt)] ^= 1;
  bad[bad.size() - 1] ^= 1;
  test::write_bytes(dir / "two.pvtc", bad);
  VerifyReport v = verify_container(dir / "two.pvtc");
  CHECK(v.status == VerifyReport::Status::Damaged);
  CHECK(v.groups == 4);
  CHECK(v.groups_good == 2);
  REQUIRE(v.problems.size() == 2);
  CHECK(v.problems[0].group == 0u);
  CHECK(v.problems[1].group == 3u);
}
