#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include <bzlib.h>

#include "io/fixtures_test.h"
#include "io/load.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {
std::vector<uint8_t> bzip2_of(const std::vector<uint8_t>& data) {
  std::vector<char> out(data.size() + data.size() / 100 + 600);
  unsigned n = unsigned(out.size());
  REQUIRE(BZ2_bzBuffToBuffCompress(out.data(), &n, reinterpret_cast<char*>(const_cast<uint8_t*>(data.data())),
                                   unsigned(data.size()), 9, 0, 0) == BZ_OK);
  return {out.begin(), out.begin() + n};
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("a 3D big-endian int16 NRRD with spacings") {
  pvtc::test::TempDir dir;
  std::vector<int16_t> v = {-5, 0, 7, 1000, -32768, 32767, 12, 13};
  write_text_and_bytes(dir / "a.nrrd",
                       "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nspacings: 0.5 0.75 2.5\n"
                       "endian: big\nencoding: raw\n\n",
                       bytes_of(v, true));
  FloatAnimation a = load_float(dir / "a.nrrd");
  REQUIRE(a.step_count() == 1);
  CHECK(a.extent == Extent3{2, 2, 2});
  CHECK(a.spacing == Spacing3{0.5, 0.75, 2.5});
  CHECK(a.source_type == VoxelType::I16);
  for (size_t i = 0; i < v.size(); ++i) CHECK(a.steps[0][i] == float(v[i]));
}

TEST_CASE("a 4D float NRRD: time is the slowest axis") {
  pvtc::test::TempDir dir;
  std::vector<float> v;
  for (int t = 0; t < 3; ++t)
    for (int i = 0; i < 6; ++i) v.push_back(float(t * 100 + i) + 0.25f);
  write_text_and_bytes(dir / "b.nrrd",
                       "NRRD0004\ntype: float\ndimension: 4\nsizes: 3 2 1 3\nendian: little\nencoding: raw\n\n",
                       bytes_of(v));
  FloatAnimation a = load_float(dir / "b.nrrd");
  REQUIRE(a.step_count() == 3);
  CHECK(a.extent == Extent3{3, 2, 1});
  CHECK(a.spacing == Spacing3{1, 1, 1});
  CHECK(a.steps[2][5] == 205.25f);
  CHECK(a.steps[1][0] == 100.25f);
}

TEST_CASE("a detached NRRD header with space directions, uint16 and float64") {
  pvtc::test::TempDir dir;
  std::vector<uint16_t> v = {1, 2, 3, 65535};
  pvtc::test::write_bytes(dir / "data.raw", bytes_of(v));
  write_text_and_bytes(dir / "c.nhdr",
                       "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 2 1\nspace: left-posterior-superior\n"
                       "space directions: (0,0.5,0) (3,0,0) (0,0,4)\nendian: little\nencoding: raw\n"
                       "data file: data.raw\n",
                       {});
  FloatAnimation a = load_float(dir / "c.nhdr");
  CHECK(a.spacing == Spacing3{0.5, 3, 4});
  CHECK(a.steps[0][3] == 65535.0f);

  std::vector<double> d = {0.5, -1e-3, 2, 4};
  write_text_and_bytes(dir / "d.nrrd",
                       "NRRD0004\ntype: double\ndimension: 3\nsizes: 1 1 4\nendian: big\nencoding: raw\n\n",
                       bytes_of(d, true));
  a = load_float(dir / "d.nrrd");
  CHECK(a.source_type == VoxelType::F64);
  CHECK(a.steps[0][1] == float(-1e-3));
}

TEST_CASE("a NRRD header that lies about the data size is a FileError naming the file") {
  pvtc::test::TempDir dir;
  const std::string header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n";
  write_text_and_bytes(dir / "short.nrrd", header, std::vector<uint8_t>(63));
  std::string msg = file_error_of([&] { load_float(dir / "short.nrrd"); });
  CHECK_THAT(msg, Contains("short.nrrd") && Contains("64 bytes") && Contains("holds 63"));

  write_text_and_bytes(dir / "long.nrrd", header, std::vector<uint8_t>(65));
  msg = file_error_of([&] { load_float(dir / "long.nrrd"); });
  CHECK_THAT(msg, Contains("long.nrrd") && Contains("64 bytes") && Contains("holds 65"));

  // Detached data are read by teem; a short data file is still caught.
  pvtc::test::write_bytes(dir / "few.raw", std::vector<uint8_t>(10));
  write_text_and_bytes(dir / "few.nhdr",
                       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\ndata file: few.raw\n", {});
  msg = file_error_of([&] { load_float(dir / "few.nhdr"); });
  CHECK_THAT(msg, Contains("few.nhdr") && Contains("10"));
}

TEST_CASE("NRRD files the importer cannot use give a clear FileError") {
  pvtc::test::TempDir dir;
  write_text_and_bytes(dir / "int.nrrd",
                       "NRRD0004\ntype: int\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: raw\n\n",
                       std::vector<uint8_t>(4));
  CHECK_THAT(file_error_of([&] { load_float(dir / "int.nrrd"); }), Contains("int.nrrd") && Contains("not supported"));
  write_text_and_bytes(dir / "2d.nrrd", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n",
                       std::vector<uint8_t>(4));
  CHECK_THAT(file_error_of([&] { load_float(dir / "2d.nrrd"); }), Contains("2d.nrrd") && Contains("3D or 4D"));
  write_text_and_bytes(dir / "bad.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 x 2\n\n", {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "bad.nrrd"); }), Contains("bad.nrrd"));
  write_text_and_bytes(dir / "huge.nrrd",
                       "NRRD0004\ntype: double\ndimension: 4\nsizes: 4000000000 4000000000 4000000000 9\n"
                       "encoding: raw\n\n",
                       {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "huge.nrrd"); }), Contains("huge.nrrd"));
}

// Found by fuzz/nrrd_fuzz (fuzz/regressions/nrrd/): a .nrrd file without the magic went to teem's other
// format readers, whose text reader leaks on malformed numbers. The importer reads NRRD only.
TEST_CASE("a .nrrd file without the NRRD magic is a FileError before teem reads it") {
  pvtc::test::TempDir dir;
  write_text_and_bytes(dir / "text.nrrd", "-pi 1 2\n3 4 5\n", {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "text.nrrd"); }),
             Contains("text.nrrd") && Contains("does not start with the magic"));
  write_text_and_bytes(dir / "short.nrrd", "NRRD", {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "short.nrrd"); }), Contains("short.nrrd") && Contains("magic"));
  write_text_and_bytes(dir / "version.nrrd", "NRRD000N\n1 2\n", {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "version.nrrd"); }), Contains("version.nrrd") && Contains("magic"));
}

TEST_CASE("save_nrrd(Animation) round trips the codes, the range and the spacing") {
  pvtc::test::TempDir dir;
  for (uint32_t steps : {1u, 4u}) {
    Animation a;
    a.extent = {5, 3, 2};
    a.spacing = {0.1, 1.0 / 3, 2};
    a.range = {-1.5, 1e6 / 7, VoxelType::I16};
    for (uint32_t t = 0; t < steps; ++t) {
      a.steps.emplace_back(a.extent.voxels());
      for (size_t i = 0; i < a.steps[t].size(); ++i) a.steps[t][i] = uint8_t((i * 37 + t * 11) % 256);
    }
    save_nrrd(dir / "rt.nrrd", a);
    CHECK_THAT(read_text(dir / "rt.nrrd"), Contains(steps == 1 ? "dimension: 3" : "dimension: 4"));
    Animation b = load_animation(dir / "rt.nrrd");
    CHECK(b.extent == a.extent);
    CHECK(b.spacing == a.spacing);
    CHECK(b.range == a.range);
    CHECK(b.steps == a.steps);
  }
}

TEST_CASE("save_nrrd(FloatAnimation) round trips exactly") {
  pvtc::test::TempDir dir;
  FloatAnimation f;
  f.extent = {3, 4, 2};
  f.spacing = {1, 1.25, 3};
  f.source_type = VoxelType::U16;
  for (int t = 0; t < 2; ++t) {
    f.steps.emplace_back(f.extent.voxels());
    for (size_t i = 0; i < f.steps[t].size(); ++i) f.steps[t][i] = float(i) * 0.1f - float(t) * 7.7f;
  }
  save_nrrd(dir / "f.nrrd", f);
  CHECK_THAT(read_text(dir / "f.nrrd"), Contains("type: float"));
  FloatAnimation g = load_float(dir / "f.nrrd");
  CHECK(g.extent == f.extent);
  CHECK(g.spacing == f.spacing);
  CHECK(g.source_type == f.source_type);
  CHECK(g.steps == f.steps);
}

TEST_CASE("save_nrrd into a missing directory is a FileError and leaves nothing behind") {
  pvtc::test::TempDir dir;
  Animation a;
  a.extent = {1, 1, 1};
  a.steps = {{7}};
  CHECK_THAT(file_error_of([&] { save_nrrd(dir / "no" / "x.nrrd", a); }), Contains("x.nrrd"));
  CHECK(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("a 4D NRRD of more steps than kMaxLoadSteps is rejected before teem reads its data") {
  pvtc::test::TempDir dir;
  const uint32_t over = kMaxLoadSteps + 1;
  write_text_and_bytes(
      dir / "many.nrrd",
      "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 1 1 " + std::to_string(over) + "\nencoding: raw\n\n",
      std::vector<uint8_t>(over));
  CHECK_THAT(file_error_of([&] { load_float(dir / "many.nrrd"); }),
             Contains("many.nrrd") && Contains(std::to_string(over) + " time steps"));
}

// Found by fuzz/nrrd_fuzz (fuzz/regressions/nrrd/gzip-100-bytes-claim-8gb): teem allocates the header's
// claim before it reads the data, so a 100-byte gzip NRRD claiming 2048³ doubles asked for 8 GB.
TEST_CASE("a compressed NRRD's claim is held to what its data can decode to before teem allocates it") {
  pvtc::test::TempDir dir;
  std::vector<uint8_t> voxels(2 * 3 * 4 * 2);
  for (size_t i = 0; i < voxels.size(); ++i) voxels[i] = uint8_t(i * 5);
  const std::string head = "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 3 4 2\nencoding: ";
  auto expect_voxels = [&](const std::filesystem::path& p) {
    FloatAnimation a = load_float(p);
    REQUIRE(a.step_count() == 2);
    for (size_t i = 0; i < voxels.size(); ++i) CHECK(a.steps[i / 24][i % 24] == float(voxels[i]));
  };
  write_text_and_bytes(dir / "gz.nrrd", head + "gzip\n\n", pvtc::test::gzip_bytes(voxels));
  expect_voxels(dir / "gz.nrrd");
  write_text_and_bytes(dir / "bz.nrrd", head + "bzip2\n\n", bzip2_of(voxels));
  expect_voxels(dir / "bz.nrrd");
  std::string text;
  for (uint8_t v : voxels) text += std::to_string(v) + " ";
  write_text_and_bytes(dir / "ascii.nrrd", head + "ascii\n\n" + text, {});
  expect_voxels(dir / "ascii.nrrd");

  const std::vector<uint8_t> zeros(1000);
  write_text_and_bytes(
      dir / "claim.nrrd",
      "NRRD0004\ntype: double\ndimension: 3\nsizes: 1024 1024 1024\nendian: little\nencoding: gzip\n\n",
      pvtc::test::gzip_bytes(zeros));
  CHECK_THAT(file_error_of([&] { load_float(dir / "claim.nrrd"); }),
             Contains("claim.nrrd") && Contains("8589934592 bytes") && Contains("stored bytes of gzip"));
  // bzip2 has no useful ratio bound: its streams are counted. 1000 zeros are not 1001 bytes.
  write_text_and_bytes(dir / "bzclaim.nrrd",
                       "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1001 1 1\nencoding: bzip2\n\n", bzip2_of(zeros));
  CHECK_THAT(file_error_of([&] { load_float(dir / "bzclaim.nrrd"); }),
             Contains("bzclaim.nrrd") && Contains("1001 bytes") && Contains("at most 1000"));
  write_text_and_bytes(dir / "hex.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 1 1\nencoding: hex\n\n0a0b0c",
                       {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "hex.nrrd"); }), Contains("hex.nrrd") && Contains("hex data"));
  write_text_and_bytes(dir / "zrl.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 1 1\nencoding: zrl\n\n",
                       {1, 2});
  CHECK_THAT(file_error_of([&] { load_float(dir / "zrl.nrrd"); }),
             Contains("zrl.nrrd") && Contains("'zrl' is not supported"));
  // Detached data are counted too: a 10-byte gzip data file cannot hold 100 MB.
  pvtc::test::write_bytes(dir / "d.raw.gz", pvtc::test::gzip_bytes(std::vector<uint8_t>(2)));
  write_text_and_bytes(
      dir / "d.nhdr",
      "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1000 1000 100\nencoding: gzip\ndata file: d.raw.gz\n", {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "d.nhdr"); }), Contains("d.nhdr") && Contains("100000000 bytes"));

  // Numbered data files ("data file: FORMAT MIN MAX STEP"), one step per file, counted file by file.
  for (int t = 0; t < 2; ++t)
    pvtc::test::write_bytes(
        dir / ("s" + std::to_string(t + 1) + ".gz"),
        pvtc::test::gzip_bytes(std::vector<uint8_t>(voxels.begin() + t * 24, voxels.begin() + (t + 1) * 24)));
  write_text_and_bytes(dir / "list.nhdr", head + "gzip\ndata file: s%d.gz 1 2 1\n", {});
  expect_voxels(dir / "list.nhdr");
  write_text_and_bytes(dir / "listclaim.nhdr",
                       "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1000 1000 10 2\nencoding: gzip\n"
                       "data file: s%d.gz 1 2 1 3\n",
                       {});
  CHECK_THAT(file_error_of([&] { load_float(dir / "listclaim.nhdr"); }),
             Contains("listclaim.nhdr") && Contains("20000000 bytes"));
}
