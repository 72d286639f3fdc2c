#include "reference/embree_range.h"

#include "reference/embree_module.h"
#include "util/module.h"

namespace pvtc::reference {

const EmbreeModule& embree_module() {
  return module_api<EmbreeModule>(kEmbreeModuleName, "slice ranges by Embree ray queries (--slice-range embree)");
}

struct EmbreeSliceRanges::Impl {
  const EmbreeModule* api = nullptr;
  void* ranges = nullptr;
  ~Impl() {
    if (ranges) api->destroy(ranges);
  }
};

EmbreeSliceRanges::EmbreeSliceRanges(const SliceGeometry& g) : impl_(std::make_unique<Impl>()) {
  impl_->api = &embree_module();
  impl_->ranges = impl_->api->create(g);
}

EmbreeSliceRanges::~EmbreeSliceRanges() = default;

SliceRange EmbreeSliceRanges::operator()(uint32_t px, uint32_t py) const {
  return impl_->api->range(impl_->ranges, px, py);
}

}  // namespace pvtc::reference
