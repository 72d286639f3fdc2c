// NetCDF input, on files written at test time by libnetcdf's own C API (netCDF-3 classic and netCDF-4).
#include <netcdf.h>
#include <catch2/catch.hpp>
#include <functional>

#include "io/animation_stream.h"
#include "io/fixtures_test.h"
#include "io/load.h"
#include "io/readers.h"
#include "io/stream_check_test.h"
#include "tests/support/temp_dir.h"
#include "util/isolated.h"

using namespace pvtc;
using namespace pvtc::io;
using namespace pvtc::io::test;
using Catch::Matchers::Contains;

namespace {

#define NC(call) REQUIRE((call) == NC_NOERR)

constexpr size_t X = 7, Y = 5, Z = 3, T = 4;  // odd sizes, x fastest

float value(size_t t, size_t z, size_t y, size_t x) { return float(1000 * t + 100 * z + 10 * y + x); }

float at(const FloatAnimation& a, size_t t, size_t z, size_t y, size_t x) {
  return a.steps[t][a.extent.index(uint32_t(x), uint32_t(y), uint32_t(z))];
}

// temp(time, z, y, x) float with _FillValue -999 at two voxels of step 1; salt(time, z, y, x) int16
// packed with scale_factor 0.5 and add_offset 10 and missing_value -1; mask(y, x); time unlimited (step
// by step, as a model writes records), with a CF time coordinate.
void write_classic(const std::filesystem::path& p, int mode) {
  int nc, dt, dz, dy, dx, vtime, vtemp, vsalt, vmask;
  NC(nc_create(p.c_str(), mode | NC_CLOBBER, &nc));
  NC(nc_def_dim(nc, "time", NC_UNLIMITED, &dt));
  NC(nc_def_dim(nc, "z", Z, &dz));
  NC(nc_def_dim(nc, "y", Y, &dy));
  NC(nc_def_dim(nc, "x", X, &dx));
  int d4[4] = {dt, dz, dy, dx};
  NC(nc_def_var(nc, "time", NC_DOUBLE, 1, &dt, &vtime));
  NC(nc_put_att_text(nc, vtime, "units", 27, "hours since 2000-01-01 00:00"));
  NC(nc_def_var(nc, "temp", NC_FLOAT, 4, d4, &vtemp));
  const float fill = -999;
  NC(nc_put_att_float(nc, vtemp, "_FillValue", NC_FLOAT, 1, &fill));
  NC(nc_def_var(nc, "salt", NC_SHORT, 4, d4, &vsalt));
  const float scale = 0.5f, offset = 10;
  const short missing = -1;
  NC(nc_put_att_float(nc, vsalt, "scale_factor", NC_FLOAT, 1, &scale));
  NC(nc_put_att_float(nc, vsalt, "add_offset", NC_FLOAT, 1, &offset));
  NC(nc_put_att_short(nc, vsalt, "missing_value", NC_SHORT, 1, &missing));
  int d2[2] = {dy, dx};
  NC(nc_def_var(nc, "mask", NC_BYTE, 2, d2, &vmask));
  NC(nc_enddef(nc));
  for (size_t t = 0; t < T; ++t) {
    std::vector<float> temp;
    std::vector<short> salt;
    for (size_t z = 0; z < Z; ++z)
      for (size_t y = 0; y < Y; ++y)
        for (size_t x = 0; x < X; ++x) {
          temp.push_back(value(t, z, y, x));
          salt.push_back(short(t * 100 + z * 10 + y + x));
        }
    if (t == 1) temp[3] = temp[40] = fill;
    if (t == 2) salt[0] = missing;
    size_t start[4] = {t, 0, 0, 0}, count[4] = {1, Z, Y, X};
    NC(nc_put_vara_float(nc, vtemp, start, count, temp.data()));
    NC(nc_put_vara_short(nc, vsalt, start, count, salt.data()));
    const double hours = 6.0 * t;
    NC(nc_put_var1_double(nc, vtime, &t, &hours));
  }
  NC(nc_close(nc));
}

// u(depth, t, lat, lon) uint16, deflated, time "t" by its axis attribute (not first, not unlimited),
// valid_range 0..60000 with one value outside it.
void write_model(const std::filesystem::path& p) {
  int nc, dz, dt, dy, dx, vtime, vu;
  NC(nc_create(p.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc));
  NC(nc_def_dim(nc, "depth", Z, &dz));
  NC(nc_def_dim(nc, "t", T, &dt));
  NC(nc_def_dim(nc, "lat", Y, &dy));
  NC(nc_def_dim(nc, "lon", X, &dx));
  NC(nc_def_var(nc, "t", NC_DOUBLE, 1, &dt, &vtime));
  NC(nc_put_att_text(nc, vtime, "axis", 1, "T"));
  int d4[4] = {dz, dt, dy, dx};
  NC(nc_def_var(nc, "u", NC_USHORT, 4, d4, &vu));
  NC(nc_def_var_deflate(nc, vu, 0, 1, 4));
  const unsigned short range[2] = {0, 60000};
  NC(nc_put_att_ushort(nc, vu, "valid_range", NC_USHORT, 2, range));
  std::vector<unsigned short> u;
  for (size_t z = 0; z < Z; ++z)
    for (size_t t = 0; t < T; ++t)
      for (size_t y = 0; y < Y; ++y)
        for (size_t x = 0; x < X; ++x) u.push_back((unsigned short)value(t, z, y, x));
  u[1] = 65000;  // outside valid_range: missing
  NC(nc_put_var_ushort(nc, vu, u.data()));
  NC(nc_close(nc));
}

LoadOptions var(const std::string& name) {
  LoadOptions o;
  o.variable = name;
  return o;
}

}  // namespace

TEST_CASE("a netCDF-3 float variable over an unlimited time: values, steps and the file's fill values") {
  pvtc::test::TempDir dir;
  for (int mode : {0, NC_64BIT_OFFSET, NC_NETCDF4}) {
    INFO("mode " << mode);
    write_classic(dir / "ocean.nc", mode);
    LoadReport report;
    FloatAnimation a = load_float(dir / "ocean.nc", var("temp"), &report);
    REQUIRE(a.step_count() == T);
    CHECK(a.extent == Extent3{X, Y, Z});
    CHECK(a.source_type == VoxelType::F32);
    bool all = true;
    for (size_t t = 0; t < T; ++t)
      for (size_t z = 0; z < Z; ++z)
        for (size_t y = 0; y < Y; ++y)
          for (size_t x = 0; x < X; ++x) {
            const size_t i = (z * Y + y) * X + x;
            const bool filled = t == 1 && (i == 3 || i == 40);
            // The default policy (min) puts the valid minimum, 0, where the file had its fill value.
            all = all && at(a, t, z, y, x) == (filled ? 0.0f : value(t, z, y, x));
          }
    CHECK(all);
    CHECK(report.fill.count.file_fill == 2);
    CHECK(report.fill.count.non_finite == 0);
    // Normalised over the valid values only: -999 does not stretch the range.
    Animation q = load_animation(dir / "ocean.nc", var("temp"));
    CHECK(q.range.min == 0);
    CHECK(q.range.max == value(T - 1, Z - 1, Y - 1, X - 1));
  }
}

TEST_CASE("netCDF scale_factor, add_offset and missing_value") {
  pvtc::test::TempDir dir;
  write_classic(dir / "ocean.nc", 0);
  LoadOptions o = var("salt");
  o.fill = {FillMode::Value, -5};
  LoadReport report;
  FloatAnimation a = load_float(dir / "ocean.nc", o, &report);
  CHECK(a.source_type == VoxelType::F32);  // packed data are real values
  CHECK(at(a, 0, 0, 0, 0) == 10);
  CHECK(at(a, 3, 2, 4, 6) == float((300 + 20 + 4 + 6) * 0.5 + 10));
  CHECK(at(a, 2, 0, 0, 0) == -5);  // the missing value, replaced by --fill -5
  CHECK(at(a, 2, 0, 0, 1) == float((200 + 1) * 0.5 + 10));
  CHECK(report.fill.count.file_fill == 1);
}

TEST_CASE("a netCDF file with several volumes wants --var, and lists them") {
  pvtc::test::TempDir dir;
  write_classic(dir / "ocean.nc", 0);
  try {
    load_float(dir / "ocean.nc");
    FAIL("no error");
  } catch (const UsageError& e) {
    CHECK_THAT(e.what(), Contains("ocean.nc") && Contains("--var") &&
                             Contains("temp(time=4*, z=3, y=5, x=7) float32") && Contains("salt("));
  }
  CHECK_THROWS_AS(load_float(dir / "ocean.nc", var("nonesuch")), UsageError);
  CHECK_THAT(file_error_of([&] { load_float(dir / "ocean.nc", var("mask")); }),
             Contains("mask(y=5, x=7)") && Contains("2 dimensions"));
}

TEST_CASE("netCDF-4: a CF time axis that is neither first nor unlimited, --time-dim, --dims, valid_range, uint16") {
  pvtc::test::TempDir dir;
  const auto p = dir / "model.nc";
  write_model(p);

  LoadReport report;
  LoadOptions o;
  o.fill = {FillMode::Max};
  FloatAnimation a = load_float(p, o, &report);  // the only 4D variable; "t" is time by its axis attribute
  REQUIRE(a.step_count() == T);
  CHECK(a.extent == Extent3{X, Y, Z});
  CHECK(a.source_type == VoxelType::U16);
  CHECK(at(a, 2, 1, 3, 4) == value(2, 1, 3, 4));
  CHECK(at(a, 0, 0, 0, 1) == value(T - 1, Z - 1, Y - 1, X - 1));  // max of the valid values
  CHECK(report.fill.count.file_fill == 1);

  // Naming the roles explicitly: depth as time, t as z.
  o.dims = "depth,t,lat,lon";
  FloatAnimation b = load_float(p, o);
  REQUIRE(b.step_count() == Z);
  CHECK(b.extent == Extent3{X, Y, T});
  CHECK(at(b, 1, 2, 3, 4) == value(2, 1, 3, 4));
  o.dims.clear();
  o.time_dim = "depth";
  CHECK(load_float(p, o).step_count() == Z);
  o.time_dim = "nonesuch";
  CHECK_THROWS_AS(load_float(p, o), UsageError);
}

TEST_CASE("a 3D netCDF variable in another order, transposed by --dims") {
  pvtc::test::TempDir dir;
  const auto p = dir / "xyz.nc";
  int nc, dx, dy, dz, v;
  NC(nc_create(p.c_str(), NC_CLOBBER, &nc));
  NC(nc_def_dim(nc, "x", X, &dx));
  NC(nc_def_dim(nc, "y", Y, &dy));
  NC(nc_def_dim(nc, "z", Z, &dz));
  int d3[3] = {dx, dy, dz};  // x slowest in the file
  NC(nc_def_var(nc, "rho", NC_DOUBLE, 3, d3, &v));
  NC(nc_enddef(nc));
  std::vector<double> vals;
  for (size_t x = 0; x < X; ++x)
    for (size_t y = 0; y < Y; ++y)
      for (size_t z = 0; z < Z; ++z) vals.push_back(value(0, z, y, x) + 0.25);
  NC(nc_put_var_double(nc, v, vals.data()));
  NC(nc_close(nc));
  LoadOptions o;
  o.dims = "z,y,x";
  FloatAnimation a = load_float(p, o);
  REQUIRE(a.step_count() == 1);
  CHECK(a.extent == Extent3{X, Y, Z});
  CHECK(a.source_type == VoxelType::F64);
  bool all = true;
  for (size_t z = 0; z < Z; ++z)
    for (size_t y = 0; y < Y; ++y)
      for (size_t x = 0; x < X; ++x) all = all && at(a, 0, z, y, x) == value(0, z, y, x) + 0.25f;
  CHECK(all);
  // Without --dims the file's order is taken as z, y, x: the extent is then reversed.
  CHECK(load_float(p).extent == Extent3{Z, Y, X});
}

TEST_CASE("a truncated or damaged NetCDF file is a FileError naming it") {
  pvtc::test::TempDir dir;
  write_classic(dir / "ocean.nc", 0);
  auto bytes = pvtc::test::read_bytes(dir / "ocean.nc");
  bytes.resize(bytes.size() / 2);
  pvtc::test::write_bytes(dir / "cut.nc", bytes);
  CHECK_THAT(file_error_of([&] { load_float(dir / "cut.nc", var("temp")); }), Contains("cut.nc"));
  pvtc::test::write_bytes(dir / "junk.nc", {'C', 'D', 'F', 1, 0xff, 0xff, 0xff, 0xff});
  CHECK_THAT(file_error_of([&] { load_float(dir / "junk.nc"); }), Contains("junk.nc"));
}

TEST_CASE("a NetCDF variable streams a hyperslab at a time, in a child or here: the whole read's values") {
  pvtc::test::TempDir dir;
  const bool isolated = GENERATE(true, false);
  set_isolation(isolated);
  for (int mode : {0, NC_64BIT_OFFSET, NC_NETCDF4}) {
    INFO("mode " << mode << (isolated ? ", isolated" : ", in-process"));
    write_classic(dir / "ocean.nc", mode);
    check_streams_as_whole(dir / "ocean.nc", var("temp"), {1, 13, 35, 50});  // _FillValue
    LoadOptions salt = var("salt");                                          // packed, missing_value
    salt.fill = {FillMode::Value, -5};
    check_streams_as_whole(dir / "ocean.nc", salt, {1, 34, 36, 100});
  }
  // valid_range, a time dimension that is neither first nor unlimited, and the axes transposed.
  write_model(dir / "model.nc");
  LoadOptions o;
  o.fill = {FillMode::Max};
  check_streams_as_whole(dir / "model.nc", o, {1, 13, 35, 50});
  o.dims = "depth,t,lat,lon";
  check_streams_as_whole(dir / "model.nc", o, {1, 13, 35, 50});
  set_isolation(true);
}

namespace {

// v(time, z, y, x) float32 or int16, 4 steps of X·Y·Z with value(), and the attributes `attrs` writes.
void write_with(const std::filesystem::path& p, nc_type type, const std::function<void(int nc, int v)>& attrs) {
  int nc, dt, dz, dy, dx, v;
  NC(nc_create(p.c_str(), NC_CLOBBER, &nc));
  NC(nc_def_dim(nc, "time", T, &dt));
  NC(nc_def_dim(nc, "z", Z, &dz));
  NC(nc_def_dim(nc, "y", Y, &dy));
  NC(nc_def_dim(nc, "x", X, &dx));
  int d4[4] = {dt, dz, dy, dx};
  NC(nc_def_var(nc, "v", type, 4, d4, &v));
  attrs(nc, v);
  NC(nc_enddef(nc));
  std::vector<float> vals;
  for (size_t t = 0; t < T; ++t)
    for (size_t i = 0; i < X * Y * Z; ++i) vals.push_back(float((t * 100 + i) % 3000));
  NC(nc_put_var_float(nc, v, vals.data()));
  NC(nc_close(nc));
}

const LoadOptions from_file{.range_from_file = true};

}  // namespace

TEST_CASE(
    "the file's own range (--range file) from a NetCDF variable's actual_range, valid_range or valid_min/valid_max") {
  pvtc::test::TempDir dir;
  const auto p = dir / "v.nc";
  write_with(p, NC_FLOAT, [](int nc, int v) {
    const float r[2] = {2, 500};
    NC(nc_put_att_float(nc, v, "actual_range", NC_FLOAT, 2, r));
    const float valid[2] = {-1, 1000};  // actual_range is preferred: it is the data's
    NC(nc_put_att_float(nc, v, "valid_range", NC_FLOAT, 2, valid));
  });
  AnimationStream s = AnimationStream::open(p, from_file);
  CHECK(s.range_source() == RangeSource::Metadata);
  CHECK(s.range() == ValueRange{2, 500, VoxelType::F32});
  // The same codes as the range given by hand, values outside it clamped.
  LoadOptions given;
  given.range = GivenRange{2, 500};
  AnimationStream g = AnimationStream::open(p, given);
  for (uint32_t t = 0; t < T; ++t) CHECK(s.step(t) == g.step(t));
  CHECK(s.step(0)[0] == 0);  // value 0, below 2
  // Without --range the range pass runs, whatever the file says.
  AnimationStream scanned = AnimationStream::open(p, {});
  CHECK(scanned.range_source() == RangeSource::Scanned);
  CHECK(scanned.range().min == 0);

  // valid_range in packed units: scaled as the values are (0.5 · v + 10).
  write_with(p, NC_SHORT, [](int nc, int v) {
    const short r[2] = {0, 3000};
    NC(nc_put_att_short(nc, v, "valid_range", NC_SHORT, 2, r));
    const float scale = 0.5f, offset = 10;
    NC(nc_put_att_float(nc, v, "scale_factor", NC_FLOAT, 1, &scale));
    NC(nc_put_att_float(nc, v, "add_offset", NC_FLOAT, 1, &offset));
  });
  CHECK(AnimationStream::open(p, from_file).range() == ValueRange{10, 1510, VoxelType::F32});
  write_with(p, NC_SHORT, [](int nc, int v) {
    const short lo = 5, hi = 2000;
    NC(nc_put_att_short(nc, v, "valid_min", NC_SHORT, 1, &lo));
    NC(nc_put_att_short(nc, v, "valid_max", NC_SHORT, 1, &hi));
  });
  AnimationStream m = AnimationStream::open(p, from_file);
  CHECK(m.range() == ValueRange{5, 2000, VoxelType::I16});
  // Values outside the valid range are the file's fill values (--fill min: code 0), counted as read.
  for (uint32_t t = 0; t < T; ++t) m.step(t);
  CHECK(m.fill().count.file_fill > 0);
  CHECK(m.fill().count.file_fill == AnimationStream::open(p, {}).fill().count.file_fill);
}

TEST_CASE("the file's own range (--range file) of a NetCDF variable that states no range, or one that is not a range") {
  pvtc::test::TempDir dir;
  const auto p = dir / "v.nc";
  write_with(p, NC_FLOAT, [](int nc, int v) {
    const float lo = 1;  // valid_min alone bounds nothing above
    NC(nc_put_att_float(nc, v, "valid_min", NC_FLOAT, 1, &lo));
  });
  CHECK_THROWS_MATCHES(AnimationStream::open(p, from_file), UsageError,
                       Catch::Matchers::Predicate<UsageError>([](const UsageError& e) {
                         return std::string(e.what()).find("states no range of its own") != std::string::npos;
                       }));
  write_with(p, NC_FLOAT, [](int nc, int v) {
    const float r[2] = {500, 2};
    NC(nc_put_att_float(nc, v, "actual_range", NC_FLOAT, 2, r));
  });
  CHECK_THAT(file_error_of([&] { AnimationStream::open(p, from_file); }),
             Contains("v.nc") && Contains("actual_range 500 .. 2 is not a range"));
  CHECK(AnimationStream::open(p, {}).range_source() == RangeSource::Scanned);  // ignored without --range file
  write_with(p, NC_FLOAT, [](int nc, int v) {
    const float r[3] = {1, 2, 3};
    NC(nc_put_att_float(nc, v, "actual_range", NC_FLOAT, 3, r));
  });
  CHECK_THAT(file_error_of([&] { AnimationStream::open(p, from_file); }), Contains("actual_range holds 3 values"));
}
