// The NRRD importer through the real load path (io::load_animation: content detection, the reader, 8-bit
// normalisation) on arbitrary bytes: attached headers, and detached ones, for which the scratch directory
// holds data files the header may name ("data file: data.raw", or data.raw.gz with "encoding: gzip").
#include <zlib.h>

#include <cstdint>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/load.h"
#include "tests/support/files.h"

namespace {

// 4096 bytes (16x16x16 uint8, 8x16x16 uint16, ...), written once per process.
void write_data_files() {
  std::vector<uint8_t> data(4096);
  for (size_t i = 0; i < data.size(); ++i) data[i] = uint8_t(i * 37 + (i >> 8));
  pvtc::fuzz::write_scratch("data.raw", data.data(), data.size());
  // A gzip stream, as teem reads for "encoding: gzip".
  const std::vector<uint8_t> gz = pvtc::test::gzip_bytes(data, Z_DEFAULT_COMPRESSION);
  pvtc::fuzz::write_scratch("data.raw.gz", gz.data(), gz.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = (write_data_files(), true);
  (void)ready;
  if (pvtc::fuzz::for_another_library(data, size)) return 0;
  auto path = pvtc::fuzz::write_scratch("input.nrrd", data, size);
  pvtc::fuzz::expect_clean([&] { pvtc::io::load_animation(path); });
  return 0;
}
