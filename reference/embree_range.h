// Per-pixel slice ranges from Embree ray queries (`--slice-range embree`, docs/reference.md): the volume's box,
// widened by a margin, as a closed triangle mesh in normalised volume coordinates; each pixel's ray v(k) = c + k·dk (k
// the slice index, as a continuous parameter) is traced forwards for the entry and backwards for the exit. The range is
// then widened by two slices against Embree's fp32 arithmetic; the renderer's exact inside test decides.
#pragma once

#include <memory>

#include "reference/renderer.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

class EmbreeSliceRanges {
 public:
  explicit EmbreeSliceRanges(const SliceGeometry& g);
  ~EmbreeSliceRanges();
  EmbreeSliceRanges(const EmbreeSliceRanges&) = delete;
  EmbreeSliceRanges& operator=(const EmbreeSliceRanges&) = delete;
  SliceRange operator()(uint32_t px, uint32_t py) const;  // thread-safe

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pvtc::reference
