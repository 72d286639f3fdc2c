// The NetCDF/HDF5 module (io/format_modules.h): netCDF-3/4 through libnetcdf, other HDF5 through libhdf5.
#include "io/format_modules.h"
#include "util/module.h"

namespace {
const pvtc::io::NetcdfModule kTable{&pvtc::io::read_netcdf, &pvtc::io::read_hdf5,    &pvtc::io::list_netcdf,
                                    &pvtc::io::list_hdf5,   &pvtc::io::netcdf_steps, &pvtc::io::hdf5_steps};
}
PVTC_MODULE(netcdf, kTable)
