// The NIfTI module (io/format_modules.h): nifti2's reader.
#include "io/format_modules.h"
#include "util/module.h"

namespace {
const pvtc::io::NiftiModule kTable{&pvtc::io::read_nifti, &pvtc::io::nifti_steps};
}
PVTC_MODULE(nifti, kTable)
