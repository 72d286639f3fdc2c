// Small animations and file surgery shared by the container tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "codec/volume.h"
#include "container/container.h"
#include "container/layout.h"
#include "util/endian.h"

namespace pvtc::test {

// T steps of extent e with a smooth, compressible pattern that differs per step.
inline Animation small_animation(Extent3 e, uint32_t steps) {
  Animation a;
  a.extent = e;
  a.spacing = {1.0, 1.5, 2.0};
  a.range = {-3.0, 7.5, VoxelType::F32};
  for (uint32_t t = 0; t < steps; ++t) {
    std::vector<uint8_t> v(e.voxels());
    for (uint64_t i = 0; i < v.size(); ++i) v[i] = uint8_t((i / 7) * 3 + t * 11);
    a.steps.push_back(std::move(v));
  }
  return a;
}

// Rewrites the header checksum after a header field was changed.
inline void reseal_header(std::vector<uint8_t>& file) {
  namespace cl = container_layout;
  store_le64(file.data() + cl::kHeaderChecksumAt, cl::checksum({file.data(), cl::kHeaderChecksumAt}));
}

// Rewrites the index checksum after an entry was changed (groups: the file's group count).
inline void reseal_index(std::vector<uint8_t>& file, uint32_t groups) {
  namespace cl = container_layout;
  uint64_t n = uint64_t(groups) * cl::kEntryBytes;
  store_le64(file.data() + cl::kHeaderBytes + n, cl::checksum({file.data() + cl::kHeaderBytes, n}));
}

inline uint8_t* entry_at(std::vector<uint8_t>& file, uint32_t group) {
  return file.data() + container_layout::kHeaderBytes + uint64_t(group) * container_layout::kEntryBytes;
}

}  // namespace pvtc::test
