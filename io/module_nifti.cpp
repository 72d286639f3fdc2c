// The NIfTI module (io/format_modules.h): nifti2's reader.
#include "io/format_modules.h"
#include "util/module.h"

namespace {
const pvtc::io::NiftiModule kTable{&pvtc::io::read_nifti};
}
PVTC_MODULE(nifti, kTable)
