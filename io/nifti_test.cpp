#include <catch2/catch.hpp>

#include "io/animation_stream.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/stream_check_test.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {

void write_gzip(const std::filesystem::path& p, const std::vector<uint8_t>& bytes) {
  pvtc::test::write_bytes(p, pvtc::test::gzip_bytes(bytes));
}

// A 4D int16 image 3×2×2 × 3 steps: voxel value 100·t + i - 5, scaled by 2 and shifted by -1.
NiftiFields fields_4d() {
  NiftiFields f;
  int16_t dim[8] = {4, 3, 2, 2, 3, 1, 1, 1};
  std::copy(dim, dim + 8, f.dim);
  f.datatype = 4;  // DT_INT16
  f.bitpix = 16;
  float pixdim[8] = {1, 0.5f, 0.75f, 2, 1, 1, 1, 1};
  std::copy(pixdim, pixdim + 8, f.pixdim);
  f.scl_slope = 2;
  f.scl_inter = -1;
  return f;
}

std::vector<int16_t> values_4d() {
  std::vector<int16_t> v;
  for (int t = 0; t < 3; ++t)
    for (int i = 0; i < 12; ++i) v.push_back(int16_t(100 * t + i - 5));
  return v;
}

void check_4d(const FloatAnimation& a) {
  REQUIRE(a.step_count() == 3);
  CHECK(a.extent == Extent3{3, 2, 2});
  CHECK(a.spacing == Spacing3{0.5, 0.75, 2});
  CHECK(a.source_type == VoxelType::F32);  // scaled values are real-valued
  auto v = values_4d();
  for (int t = 0; t < 3; ++t)
    for (int i = 0; i < 12; ++i) CHECK(a.steps[t][i] == float(2 * v[t * 12 + i] - 1));
}

}  // namespace

TEST_CASE("a 4D NIfTI-1 .nii with scl_slope and scl_inter") {
  pvtc::test::TempDir dir;
  for (bool big : {false, true}) {
    pvtc::test::write_bytes(dir / "a.nii", nifti1_file(fields_4d(), bytes_of(values_4d(), big), big));
    check_4d(load_float(dir / "a.nii"));
  }
}

TEST_CASE("a 4D NIfTI-1 .nii.gz") {
  pvtc::test::TempDir dir;
  write_gzip(dir / "a.nii.gz", nifti1_file(fields_4d(), bytes_of(values_4d())));
  check_4d(load_float(dir / "a.nii.gz"));
}

TEST_CASE("3D NIfTI-1 uint8, uint16, float32 and float64 keep their values") {
  pvtc::test::TempDir dir;
  NiftiFields f;
  f.dim[1] = 2;
  f.dim[2] = 2;
  f.dim[3] = 1;
  f.datatype = 2;
  f.bitpix = 8;
  pvtc::test::write_bytes(dir / "u8.nii", nifti1_file(f, {0, 10, 200, 255}));
  auto a = load_float(dir / "u8.nii");
  CHECK(a.source_type == VoxelType::U8);
  CHECK(a.steps[0] == std::vector<float>{0, 10, 200, 255});
  // Only 8-bit data are kept as codes by load_animation; they are not stretched.
  CHECK(load_animation(dir / "u8.nii").steps[0] == std::vector<uint8_t>{0, 10, 200, 255});

  f.datatype = 512;  // DT_UINT16
  f.bitpix = 16;
  pvtc::test::write_bytes(dir / "u16.nii",
                          nifti1_file(f, bytes_of(std::vector<uint16_t>{1, 2, 60000, 65535}, true), true));
  CHECK(load_float(dir / "u16.nii").steps[0] == std::vector<float>{1, 2, 60000, 65535});

  f.datatype = 16;  // DT_FLOAT32
  f.bitpix = 32;
  pvtc::test::write_bytes(dir / "f32.nii", nifti1_file(f, bytes_of(std::vector<float>{-1.5f, 0, 2.25f, 1e20f})));
  CHECK(load_float(dir / "f32.nii").steps[0] == std::vector<float>{-1.5f, 0, 2.25f, 1e20f});

  f.datatype = 64;  // DT_FLOAT64
  f.bitpix = 64;
  pvtc::test::write_bytes(dir / "f64.nii", nifti1_file(f, bytes_of(std::vector<double>{0.5, -2, 3, 4}, true), true));
  a = load_float(dir / "f64.nii");
  CHECK(a.source_type == VoxelType::F64);
  CHECK(a.steps[0] == std::vector<float>{0.5f, -2, 3, 4});
}

TEST_CASE("a NIfTI file shorter or longer than its header says is a FileError naming it") {
  pvtc::test::TempDir dir;
  auto bytes = nifti1_file(fields_4d(), bytes_of(values_4d()));
  auto cut = bytes;
  cut.resize(cut.size() - 3);
  pvtc::test::write_bytes(dir / "cut.nii", cut);
  CHECK_THAT(file_error_of([&] { load_float(dir / "cut.nii"); }),
             Contains("cut.nii") && Contains("424 bytes") && Contains("holds 421"));
  auto extra = bytes;
  extra.push_back(0);
  pvtc::test::write_bytes(dir / "extra.nii", extra);
  CHECK_THAT(file_error_of([&] { load_float(dir / "extra.nii"); }), Contains("extra.nii") && Contains("holds 425"));
  write_gzip(dir / "cut.nii.gz", cut);
  CHECK_THAT(file_error_of([&] { load_float(dir / "cut.nii.gz"); }), Contains("cut.nii.gz"));
}

// Found by fuzz/nifti_fuzz (fuzz/regressions/nifti/negative-offset-claims-19tb): a
// vox_offset libnifti turns into a negative offset skipped the length check, and libnifti allocated the
// header's 19 TB before reading failed.
TEST_CASE("a NIfTI file with a negative data offset is still checked against the header's sizes") {
  pvtc::test::TempDir dir;
  NiftiFields f;
  f.dim[1] = 4096, f.dim[2] = 4096, f.dim[3] = 4096;
  std::vector<uint8_t> file = nifti1_file(f, std::vector<uint8_t>(64));
  const float offset = -1e30f;
  std::memcpy(file.data() + 108, &offset, 4);  // vox_offset
  std::memset(file.data() + 344, 0, 4);        // no magic: libnifti reads it as ANALYZE 7.5, offset and all
  pvtc::test::write_bytes(dir / "negative.nii", file);
  CHECK_THAT(file_error_of([&] { load_float(dir / "negative.nii"); }),
             Contains("negative.nii") && Contains("at offset -") && Contains("the file holds 416"));
}

// A .nii.gz's length says nothing of its voxels: the claim is held to what deflate can expand it to.
TEST_CASE("a .nii.gz claiming more voxels than deflate can expand its bytes to is rejected before reading") {
  pvtc::test::TempDir dir;
  NiftiFields f;
  f.dim[1] = 4096, f.dim[2] = 4096, f.dim[3] = 4096;  // 64 GiB of uint8
  write_gzip(dir / "claim.nii.gz", nifti1_file(f, std::vector<uint8_t>(64)));
  CHECK_THAT(file_error_of([&] { load_float(dir / "claim.nii.gz"); }),
             Contains("claim.nii.gz") && Contains("68719477088 bytes") && Contains("compressed"));
}

TEST_CASE("NIfTI files of unsupported shape or type are rejected") {
  pvtc::test::TempDir dir;
  NiftiFields f;
  f.dim[0] = 5;
  f.dim[5] = 2;
  pvtc::test::write_bytes(dir / "5d.nii", nifti1_file(f, {1, 2}));
  CHECK_THAT(file_error_of([&] { load_float(dir / "5d.nii"); }), Contains("5d.nii") && Contains("dim[5]"));
  NiftiFields g;
  g.datatype = 8;  // DT_INT32
  g.bitpix = 32;
  pvtc::test::write_bytes(dir / "i32.nii", nifti1_file(g, {1, 2, 3, 4}));
  CHECK_THAT(file_error_of([&] { load_float(dir / "i32.nii"); }), Contains("i32.nii") && Contains("not supported"));
}

// Found by the CI's fuzz run (fuzz/nifti_fuzz, a slow unit): NIfTI-2 has 64-bit dims, and a 4 KB .nii.gz
// of one-voxel steps inflates to millions of them, each a separate volume. The step limit is checked
// from the header, before any voxel is read.
TEST_CASE("a NIfTI-2 file with more steps than kMaxLoadSteps is rejected, one at the limit loads") {
  pvtc::test::TempDir dir;
  const int64_t over = int64_t(kMaxLoadSteps) + 1;
  const int64_t over_dim[8] = {4, 1, 1, 1, over, 1, 1, 1};
  write_gzip(dir / "many.nii.gz", nifti2_uint8_file(over_dim, std::vector<uint8_t>(size_t(over), 7)));
  CHECK_THAT(file_error_of([&] { load_float(dir / "many.nii.gz"); }),
             Contains("many.nii.gz") && Contains(std::to_string(over) + " time steps") &&
                 Contains("at most " + std::to_string(kMaxLoadSteps)));

  const int64_t at_dim[8] = {4, 1, 1, 1, int64_t(kMaxLoadSteps), 1, 1, 1};
  std::vector<uint8_t> data(kMaxLoadSteps);
  for (size_t t = 0; t < data.size(); ++t) data[t] = uint8_t(t * 7);
  pvtc::test::write_bytes(dir / "limit.nii", nifti2_uint8_file(at_dim, data));
  const FloatAnimation a = load_float(dir / "limit.nii");
  REQUIRE(a.step_count() == kMaxLoadSteps);
  CHECK(a.extent == Extent3{1, 1, 1});
  CHECK(a.steps[kMaxLoadSteps - 1] == std::vector<float>{float(uint8_t((kMaxLoadSteps - 1) * 7))});
}

// Found by fuzz/nifti_fuzz (fuzz/regressions/nifti/nifti2-dim0-stack-overflow): libnifti2 loops up to a
// NIfTI-2 header's dim[0] writing into its 8-entry copy of dim[], far past the stack. The header is now
// checked before libnifti sees it.
TEST_CASE("a NIfTI header whose dim[0] is not 1..7, or that is cut short, is rejected before libnifti reads it") {
  pvtc::test::TempDir dir;
  const int64_t dim[8] = {3, 2, 1, 1, 1, 1, 1, 1};
  std::vector<uint8_t> n2 = nifti2_uint8_file(dim, {1, 2});
  pvtc::test::write_bytes(dir / "good.nii", n2);
  CHECK(load_float(dir / "good.nii").steps[0] == std::vector<float>{1, 2});

  std::vector<uint8_t> bad = n2;
  const int64_t dim0 = 0x604000;
  std::memcpy(bad.data() + 16, &dim0, 8);
  pvtc::test::write_bytes(dir / "dim0.nii", bad);
  CHECK_THAT(file_error_of([&] { load_float(dir / "dim0.nii"); }),
             Contains("dim0.nii") && Contains("dim[0] = 6307840"));
  write_gzip(dir / "dim0.nii.gz", bad);
  CHECK_THAT(file_error_of([&] { load_float(dir / "dim0.nii.gz"); }), Contains("dim[0] = 6307840"));

  NiftiFields f;
  f.dim[0] = 9;
  pvtc::test::write_bytes(dir / "n1.nii", nifti1_file(f, {1}, /*big_endian=*/true));
  CHECK_THAT(file_error_of([&] { load_float(dir / "n1.nii"); }), Contains("n1.nii") && Contains("dim[0] = 9"));

  pvtc::test::write_bytes(dir / "short.nii", std::vector<uint8_t>(n2.begin(), n2.begin() + 300));
  CHECK_THAT(file_error_of([&] { load_float(dir / "short.nii"); }),
             Contains("short.nii") && Contains("holds 300 bytes") && Contains("540-byte"));
}

// libnifti prints its reasons to stderr ("** ERROR: ..."); the importer puts them into its message instead.
TEST_CASE("libnifti's own error lines are part of the FileError") {
  pvtc::test::TempDir dir;
  NiftiFields f;
  f.dim[1] = 2, f.dim[2] = 2, f.dim[3] = 1;
  f.datatype = 9999;  // no such datatype: libnifti refuses the header
  pvtc::test::write_bytes(dir / "dt.nii", nifti1_file(f, {1, 2, 3, 4}));
  CHECK_THAT(file_error_of([&] { load_float(dir / "dt.nii"); }),
             Contains("dt.nii") && Contains("(libnifti: ** ERROR") && Contains("bad datatype"));
}

TEST_CASE("a NIfTI file streams a step at a time, plain or gzip, either byte order, scaled or not") {
  pvtc::test::TempDir dir;
  // 40x30x20 int16 x 3 steps: 24000 voxels a step, so chunks of 1000 and 7001 cross slices and steps.
  NiftiFields f;
  int16_t dim[8] = {4, 40, 30, 20, 3, 1, 1, 1};
  std::copy(dim, dim + 8, f.dim);
  f.datatype = 4;  // DT_INT16
  f.bitpix = 16;
  std::vector<int16_t> v;
  for (int i = 0; i < 40 * 30 * 20 * 3; ++i) v.push_back(int16_t((i * 37) % 20011 - 9000));
  for (bool big : {false, true})
    for (bool scaled : {false, true}) {
      f.scl_slope = scaled ? 0.25f : 0;
      f.scl_inter = scaled ? 3 : 0;
      INFO((big ? "big" : "little") << "-endian, " << (scaled ? "scaled" : "unscaled"));
      const std::vector<uint8_t> file = nifti1_file(f, bytes_of(v, big), big);
      pvtc::test::write_bytes(dir / "a.nii", file);
      write_gzip(dir / "a.nii.gz", file);
      check_streams_as_whole(dir / "a.nii", {}, {1000, 7001});
      check_streams_as_whole(dir / "a.nii.gz", {}, {1000, 7001});
    }
  // A gzip file read out of order starts its stream again.
  std::unique_ptr<StepReader> r = open_step_reader(dir / "a.nii.gz", {});
  std::vector<float> late(10), early(10);
  r->read(2, 5, late);
  r->read(0, 5, early);
  const FloatAnimation whole = load_float(dir / "a.nii.gz");
  CHECK(std::equal(late.begin(), late.end(), whole.steps[2].begin() + 5));
  CHECK(std::equal(early.begin(), early.end(), whole.steps[0].begin() + 5));
}

TEST_CASE("NIfTI cal_min/cal_max are the file's range where cal_max > cal_min") {
  pvtc::test::TempDir dir;
  NiftiFields f = fields_4d();
  f.cal_min = -20;
  f.cal_max = 700;
  pvtc::test::write_bytes(dir / "a.nii", nifti1_file(f, bytes_of(values_4d())));
  LoadOptions o;
  o.range_from_file = true;
  AnimationStream s = AnimationStream::open(dir / "a.nii", o);
  CHECK(s.range_source() == RangeSource::Metadata);
  CHECK(s.range() == ValueRange{-20, 700, VoxelType::F32});
  CHECK(AnimationStream::open(dir / "a.nii", {}).range_source() == RangeSource::Scanned);
  for (auto [lo, hi] : {std::pair{0.0f, 0.0f}, {-20.0f, -20.0f}, {5.0f, -30.0f}}) {  // unset, empty, reversed
    f.cal_min = lo;
    f.cal_max = hi;
    pvtc::test::write_bytes(dir / "a.nii", nifti1_file(f, bytes_of(values_4d())));
    CHECK_THROWS_AS(AnimationStream::open(dir / "a.nii", o), UsageError);
  }
}
