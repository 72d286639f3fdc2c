// The Embree module's entry (reference/embree_module.h).
#include "reference/embree_module.h"

#include "util/module.h"

namespace {
const pvtc::reference::EmbreeModule kTable{&pvtc::reference::create_embree_ranges,
                                           &pvtc::reference::destroy_embree_ranges, &pvtc::reference::embree_range};
}
PVTC_MODULE(embree, kTable)
