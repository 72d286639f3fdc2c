// reference/ internal: the Embree module (util/module.h, reference/embree_scene.cpp). Embree's library (and
// its ~1.6 ms of every process's start-up) is loaded only when a render asks for --slice-range embree.
#pragma once

#include <cstdint>

#include "reference/renderer.h"
#include "reference/slice_geometry.h"

namespace pvtc::reference {

inline constexpr const char* kEmbreeModuleName = "embree";
inline constexpr const char* kEmbreeModuleFormats = "per-pixel slice ranges by ray queries (Embree)";

struct EmbreeModule {
  void* (*create)(const SliceGeometry& g);  // the box scene of EmbreeSliceRanges; throws std::runtime_error
  void (*destroy)(void* ranges);
  SliceRange (*range)(const void* ranges, uint32_t px, uint32_t py);  // thread-safe
};

const EmbreeModule& embree_module();  // throws pvtc::ModuleError if the module cannot be loaded

// The module's functions (embree_scene.cpp).
void* create_embree_ranges(const SliceGeometry& g);
void destroy_embree_ranges(void* ranges);
SliceRange embree_range(const void* ranges, uint32_t px, uint32_t py);

}  // namespace pvtc::reference
