// pvtc import --list (io::list_input) on files written by each library.
#include <hdf5.h>
#include <netcdf.h>
#include <catch2/catch.hpp>

#include "io/fixtures_test.h"
#include "io/load.h"
#include "tests/support/temp_dir.h"

using namespace pvtc;
using namespace pvtc::io;
using Catch::Matchers::Contains;

namespace {
std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}
}  // namespace

TEST_CASE("listing shows NetCDF variables and HDF5 datasets with their dimensions and types") {
  pvtc::test::TempDir dir;
  int nc, dt, dz, dy, dx, v, c;
  const auto p = dir / "a.nc";
  REQUIRE(nc_create(p.c_str(), NC_CLOBBER, &nc) == NC_NOERR);
  nc_def_dim(nc, "time", NC_UNLIMITED, &dt);
  nc_def_dim(nc, "z", 2, &dz);
  nc_def_dim(nc, "y", 3, &dy);
  nc_def_dim(nc, "x", 4, &dx);
  int d4[4] = {dt, dz, dy, dx};
  nc_def_var(nc, "temp", NC_FLOAT, 4, d4, &v);
  nc_def_var(nc, "x", NC_DOUBLE, 1, &dx, &c);
  REQUIRE(nc_close(nc) == NC_NOERR);
  const std::string s = joined(list_input(p));
  CHECK_THAT(s, Contains("NetCDF-3") && Contains("temp(time=0*, z=2, y=3, x=4) float32  (a volume)") &&
                    Contains("x(x=4) float64  (coordinate)"));

  const auto h = dir / "b.h5";
  hid_t f = H5Fcreate(h.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t g = H5Gcreate2(f, "/g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t dims[3] = {2, 3, 4};
  hid_t space = H5Screate_simple(3, dims, nullptr);
  hid_t ds = H5Dcreate2(g, "d", H5T_STD_I16LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dclose(ds), H5Sclose(space), H5Gclose(g), H5Fclose(f);
  CHECK_THAT(joined(list_input(h)), Contains("HDF5 datasets") && Contains("/g/d(dim0=2, dim1=3, dim2=4) int16"));
}

TEST_CASE("listing a sequence names its files, and a single volume has nothing to list") {
  pvtc::test::TempDir dir;
  std::filesystem::create_directory(dir / "seq");
  pvtc::test::write_bytes(dir / "seq" / "s1.raw", {1});
  pvtc::test::write_bytes(dir / "seq" / "s2.raw", {2});
  CHECK_THAT(joined(list_input(dir / "seq")), Contains("2 files") && Contains("s2.raw"));
  pvtc::test::write_bytes(dir / "v.nrrd", {'N', 'R', 'R', 'D', '0', '0', '0', '4', '\n'});
  CHECK_THROWS_AS(list_input(dir / "v.nrrd"), UsageError);
}
