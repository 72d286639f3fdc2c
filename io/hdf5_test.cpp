// HDF5 input, on files written at test time by libhdf5's own C API (datasets in groups, dimension
// scales, chunked and compressed storage).
#include <hdf5.h>
#include <hdf5_hl.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "io/animation_stream.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/stream_check_test.h"
#include "tests/support/temp_dir.h"
#include "util/isolated.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {

#define H5OK(call) REQUIRE((call) >= 0)

constexpr hsize_t X = 5, Y = 3, Z = 4, T = 3;

float value(hsize_t t, hsize_t z, hsize_t y, hsize_t x) { return float(t) * 0.5f + float(z) * 30 + float(y * 7 + x); }

float at(const FloatAnimation& a, hsize_t t, hsize_t z, hsize_t y, hsize_t x) {
  return a.steps[t][a.extent.index(uint32_t(x), uint32_t(y), uint32_t(z))];
}

hid_t dataset(hid_t loc, const char* name, hid_t type, std::vector<hsize_t> dims, bool chunked = false) {
  hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked) {
    H5Pset_chunk(dcpl, int(dims.size()), dims.data());
    H5Pset_deflate(dcpl, 6);
  }
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t ds = H5Dcreate2(loc, name, type, space, lcpl, dcpl, H5P_DEFAULT);
  H5Pclose(lcpl);
  H5Pclose(dcpl);
  H5Sclose(space);
  REQUIRE(ds >= 0);
  return ds;
}

// /fields/density (time, z, y, x) float32, compressed, NaN at one voxel and _FillValue -1 at another;
// /grid/u16 (z, y, x) uint16 of odd sizes; /scaled (z, y, x) int8 packed by scale_factor / add_offset.
void write_file(const std::filesystem::path& p) {
  hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  std::vector<float> d;
  for (hsize_t t = 0; t < T; ++t)
    for (hsize_t z = 0; z < Z; ++z)
      for (hsize_t y = 0; y < Y; ++y)
        for (hsize_t x = 0; x < X; ++x) d.push_back(value(t, z, y, x));
  d[7] = NAN;
  d[60 + 2] = -1;  // step 1
  hid_t ds = dataset(f, "/fields/density", H5T_IEEE_F32LE, {T, Z, Y, X}, true);
  H5OK(H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.data()));
  hid_t one = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(ds, "_FillValue", H5T_IEEE_F32LE, one, H5P_DEFAULT, H5P_DEFAULT);
  const float fill = -1;
  H5OK(H5Awrite(a, H5T_NATIVE_FLOAT, &fill));
  H5Aclose(a);
  H5Dclose(ds);

  std::vector<uint16_t> u;
  for (hsize_t i = 0; i < X * Y * Z; ++i) u.push_back(uint16_t(i * 1000 + 1));
  ds = dataset(f, "/grid/u16", H5T_STD_U16BE, {Z, Y, X});  // big-endian on disk; HDF5 converts
  H5OK(H5Dwrite(ds, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, u.data()));
  H5Dclose(ds);

  std::vector<int8_t> s;
  for (hsize_t i = 0; i < X * Y * Z; ++i) s.push_back(int8_t(int(i) - 30));
  ds = dataset(f, "/scaled", H5T_STD_I8LE, {Z, Y, X});
  H5OK(H5Dwrite(ds, H5T_NATIVE_INT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()));
  const double scale = 0.25, offset = 100;
  a = H5Acreate2(ds, "scale_factor", H5T_IEEE_F64LE, one, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(H5Awrite(a, H5T_NATIVE_DOUBLE, &scale));
  H5Aclose(a);
  a = H5Acreate2(ds, "add_offset", H5T_IEEE_F64LE, one, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(H5Awrite(a, H5T_NATIVE_DOUBLE, &offset));
  H5Aclose(a);
  H5Dclose(ds);
  H5Sclose(one);
  H5Fclose(f);
}

LoadOptions var(const std::string& name) {
  LoadOptions o;
  o.variable = name;
  return o;
}

}  // namespace

TEST_CASE("an HDF5 4D float dataset by path: values, NaN and _FillValue counted and replaced") {
  pvtc::test::TempDir dir;
  write_file(dir / "sim.h5");
  for (const char* name : {"/fields/density", "density"}) {
    LoadReport report;
    LoadOptions o = var(name);
    o.fill = {FillMode::Value, 42};
    FloatAnimation a = load_float(dir / "sim.h5", o, &report);
    REQUIRE(a.step_count() == T);
    CHECK(a.extent == Extent3{X, Y, Z});
    CHECK(a.source_type == VoxelType::F32);
    bool all = true;
    for (hsize_t t = 0; t < T; ++t)
      for (hsize_t z = 0; z < Z; ++z)
        for (hsize_t y = 0; y < Y; ++y)
          for (hsize_t x = 0; x < X; ++x) {
            const hsize_t i = ((t * Z + z) * Y + y) * X + x;
            all = all && at(a, t, z, y, x) == (i == 7 || i == 62 ? 42.0f : value(t, z, y, x));
          }
    CHECK(all);
    CHECK(report.fill.count.non_finite == 1);
    CHECK(report.fill.count.file_fill == 1);
  }
}

TEST_CASE("HDF5 integer datasets: big-endian uint16 of odd sizes, packed int8") {
  pvtc::test::TempDir dir;
  write_file(dir / "sim.h5");
  FloatAnimation u = load_float(dir / "sim.h5", var("/grid/u16"));
  REQUIRE(u.step_count() == 1);
  CHECK(u.extent == Extent3{X, Y, Z});
  CHECK(u.source_type == VoxelType::U16);
  for (uint32_t i = 0; i < X * Y * Z; ++i) CHECK(u.steps[0][i] == float(i * 1000 + 1));
  FloatAnimation s = load_float(dir / "sim.h5", var("scaled"));
  CHECK(s.source_type == VoxelType::F32);
  for (uint32_t i = 0; i < X * Y * Z; ++i) CHECK(s.steps[0][i] == float((int(i) - 30) * 0.25 + 100));
  // Three candidates without --var: a usage error that lists them with their shapes.
  try {
    load_float(dir / "sim.h5");
    FAIL("no error");
  } catch (const UsageError& e) {
    CHECK_THAT(e.what(), Contains("/fields/density(dim0=3, dim1=4, dim2=3, dim3=5) float32") &&
                             Contains("/grid/u16(dim0=4, dim1=3, dim2=5) uint16"));
  }
}

TEST_CASE("HDF5 dimension scales name the dimensions, and an unlimited one is time") {
  pvtc::test::TempDir dir;
  const auto p = dir / "scales.h5";
  hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  // (z, step, y, x) with step unlimited, chunked as extendible datasets must be.
  hsize_t dims[4] = {Z, T, Y, X}, maxdims[4] = {Z, H5S_UNLIMITED, Y, X};
  hid_t space = H5Screate_simple(4, dims, maxdims);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5OK(H5Pset_chunk(dcpl, 4, dims));
  hid_t ds = H5Dcreate2(f, "v", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  std::vector<double> d;
  for (hsize_t z = 0; z < Z; ++z)
    for (hsize_t t = 0; t < T; ++t)
      for (hsize_t y = 0; y < Y; ++y)
        for (hsize_t x = 0; x < X; ++x) d.push_back(value(t, z, y, x));
  H5OK(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.data()));
  const char* names[4] = {"depth", "step", "lat", "lon"};
  for (unsigned i = 0; i < 4; ++i) {
    hid_t s1 = H5Screate_simple(1, &dims[i], nullptr);
    hid_t scale = H5Dcreate2(f, names[i], H5T_IEEE_F64LE, s1, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5OK(H5DSset_scale(scale, names[i]));
    H5OK(H5DSattach_scale(ds, scale, i));
    H5Dclose(scale);
    H5Sclose(s1);
  }
  H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);

  FloatAnimation a = load_float(p);  // the scales are coordinates, so "v" is the only candidate
  REQUIRE(a.step_count() == T);
  CHECK(a.extent == Extent3{X, Y, Z});
  CHECK(at(a, 2, 3, 1, 4) == value(2, 3, 1, 4));
  LoadOptions o;
  o.time_dim = "depth";
  CHECK(load_float(p, o).step_count() == Z);
}

TEST_CASE("an HDF5 dataset claiming more than its file can hold is refused before allocation") {
  pvtc::test::TempDir dir;
  const auto p = dir / "huge.h5";
  hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  // 4096³ × 16 float32 = 4 TB, chunked and never written: the file is a few KB.
  hsize_t dims[4] = {16, 4096, 4096, 4096}, chunk[4] = {1, 64, 64, 64};
  hid_t space = H5Screate_simple(4, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5OK(H5Pset_chunk(dcpl, 4, chunk));
  hid_t ds = H5Dcreate2(f, "big", H5T_IEEE_F32LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);
  CHECK_THAT(file_error_of([&] { load_float(p); }),
             Contains("huge.h5") && Contains("claims") && Contains("more than the file"));
}

TEST_CASE("a damaged HDF5 file is a FileError with HDF5's reason") {
  pvtc::test::TempDir dir;
  write_file(dir / "sim.h5");
  auto bytes = pvtc::test::read_bytes(dir / "sim.h5");
  bytes.resize(600);
  pvtc::test::write_bytes(dir / "cut.h5", bytes);
  CHECK_THAT(file_error_of([&] { load_float(dir / "cut.h5", var("/grid/u16")); }), Contains("cut.h5"));
}

TEST_CASE("an HDF5 dataset streams a hyperslab at a time, in a child or here: the whole read's values") {
  pvtc::test::TempDir dir;
  write_file(dir / "sim.h5");
  const bool isolated = GENERATE(true, false);
  set_isolation(isolated);
  INFO((isolated ? "isolated" : "in-process"));
  check_streams_as_whole(dir / "sim.h5", var("/fields/density"), {1, 14, 15, 16, 31});  // NaN, _FillValue
  check_streams_as_whole(dir / "sim.h5", var("/grid/u16"), {1, 7, 15});                 // big-endian, 3D
  check_streams_as_whole(dir / "sim.h5", var("/scaled"), {2, 16});                      // packed
  set_isolation(true);
}

TEST_CASE("the file's own range (--range file) from an HDF5 dataset's actual_range") {
  pvtc::test::TempDir dir;
  write_file(dir / "sim.h5");
  hid_t f = H5Fopen((dir / "sim.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t ds = H5Dopen2(f, "/fields/density", H5P_DEFAULT);
  const hsize_t two = 2;
  hid_t space = H5Screate_simple(1, &two, nullptr);
  hid_t a = H5Acreate2(ds, "actual_range", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const double r[2] = {-4, 250};
  H5OK(H5Awrite(a, H5T_NATIVE_DOUBLE, r));
  H5Aclose(a);
  H5Sclose(space);
  H5Dclose(ds);
  H5Fclose(f);
  LoadOptions o = var("density");
  o.range_from_file = true;
  AnimationStream s = AnimationStream::open(dir / "sim.h5", o);
  CHECK(s.range_source() == RangeSource::Metadata);
  CHECK(s.range() == ValueRange{-4, 250, VoxelType::F32});
  o.variable = "/grid/u16";  // states none
  CHECK_THROWS_AS(AnimationStream::open(dir / "sim.h5", o), UsageError);
}
