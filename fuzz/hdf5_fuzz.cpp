// The HDF5 importer (libhdf5, or libnetcdf for netCDF-4 files) through the real load path on arbitrary bytes: the
// listing (pvtc import --list) and io::load_animation, with the default options.
#include <cstdint>

#include "fuzz/fuzz_support.h"
#include "io/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto path = pvtc::fuzz::write_scratch("input.h5", data, size);
  pvtc::io::LoadOptions opt;
  opt.max_dense_voxels = uint64_t(1) << 22;  // OpenVDB: 16 MB of floats, inside the fuzzer's memory limit
  pvtc::fuzz::expect_clean([&] { pvtc::io::list_input(path, opt); });
  pvtc::fuzz::expect_clean([&] { pvtc::io::load_animation(path, opt); });
  return 0;
}
