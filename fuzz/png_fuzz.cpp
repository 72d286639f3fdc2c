// The PNG reader (compare/png_io.cpp: libpng with its setjmp error path, the transforms to 8/16-bit
// samples, the image's size checks) on arbitrary bytes, through compare::read_image as `pvtc compare` and
// the golden checks call it. Inputs without the PNG signature would go to the OpenImageIO module, which this
// target does not fuzz: they are skipped.
#include <cstdint>

#include "compare/image_io.h"
#include "compare/png_io.h"
#include "fuzz/fuzz_support.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = pvtc::fuzz::write_scratch("input.png", data, size);
  if (!pvtc::compare::is_png_file(path)) return 0;
  try {
    const pvtc::compare::Image img = pvtc::compare::read_image(path);
    // What the comparison then reads: every sample within its type's range.
    const double full = pvtc::compare::full_scale(img.type());
    for (float v : img.samples())
      if (!(v >= 0 && v <= full)) __builtin_trap();
  } catch (const pvtc::FileError&) {
  }
  return 0;
}
