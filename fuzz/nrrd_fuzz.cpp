// The NRRD importer through the real load path (io::load_animation: content detection, the reader, 8-bit
// normalisation) on arbitrary bytes: attached headers, and detached ones, for which the scratch directory
// holds data files the header may name ("data file: data.raw", or data.raw.gz with "encoding: gzip").
#include <zlib.h>

#include <cstdint>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/load.h"

namespace {

// 4096 bytes (16x16x16 uint8, 8x16x16 uint16, ...), written once per process.
void write_data_files() {
  std::vector<uint8_t> data(4096);
  for (size_t i = 0; i < data.size(); ++i) data[i] = uint8_t(i * 37 + (i >> 8));
  pvtc::fuzz::write_scratch("data.raw", data.data(), data.size());
  uLongf gz_size = compressBound(uLong(data.size())) + 64;
  std::vector<uint8_t> gz(gz_size);
  // A gzip stream (windowBits 31), as teem writes and reads for "encoding: gzip".
  z_stream z{};
  deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 31, 8, Z_DEFAULT_STRATEGY);
  z.next_in = data.data();
  z.avail_in = uInt(data.size());
  z.next_out = gz.data();
  z.avail_out = uInt(gz.size());
  deflate(&z, Z_FINISH);
  gz.resize(z.total_out);
  deflateEnd(&z);
  pvtc::fuzz::write_scratch("data.raw.gz", gz.data(), gz.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = (write_data_files(), true);
  (void)ready;
  auto path = pvtc::fuzz::write_scratch("input.nrrd", data, size);
  pvtc::fuzz::expect_clean([&] { pvtc::io::load_animation(path); });
  return 0;
}
