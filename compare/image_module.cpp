// The OpenImageIO module's entry (compare/image_module.h).
#include "compare/image_module.h"

#include "util/module.h"

namespace {
const pvtc::compare::ImageModule kTable{&pvtc::compare::read_image_oiio, &pvtc::compare::write_image_oiio};
}
PVTC_MODULE(image, kTable)
