// The NIfTI importer through the real load path (io::load_animation: detection, the reader, 8-bit
// normalisation) on arbitrary bytes: a gzip stream is named .nii.gz, a header with the two-file magic
// "ni1" is named .hdr with a fixed .img beside it, and anything else is a single-file .nii.
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = [] {
    std::vector<uint8_t> img(4096);
    for (size_t i = 0; i < img.size(); ++i) img[i] = uint8_t(i * 37 + (i >> 8));
    pvtc::fuzz::write_scratch("input.img", img.data(), img.size());
    return true;
  }();
  (void)ready;
  if (pvtc::fuzz::for_another_library(data, size)) return 0;
  const char* name = "input.nii";
  if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b)
    name = "input.nii.gz";
  else if (size >= 348 && std::memcmp(data + 344, "ni1", 3) == 0)
    name = "input.hdr";
  auto path = pvtc::fuzz::write_scratch(name, data, size);
  pvtc::fuzz::expect_clean([&] { pvtc::io::load_animation(path); });
  return 0;
}
