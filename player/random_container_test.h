// The player tests' input: a container of random payloads (any bytes are valid R8 voxels and BC1/BC2
// blocks), half of each payload in runs so that LZO has something to compress. Deterministic per seed.
#pragma once

#include <filesystem>
#include <random>
#include <vector>

#include "container/container.h"

namespace pvtc::test {

inline void write_random_container(const std::filesystem::path& path, Format f, Stage1 s1, Extent3 e, uint32_t steps,
                                   uint32_t seed) {
  ContainerHeader h;
  h.format = f;
  h.layout = f == Format::Raw ? Layout::Linear : Layout::BlockArray;
  h.stage1 = s1;
  h.extent = e;
  h.steps = steps;
  h.encoding.format = f;
  ContainerWriter w(path, h);
  std::mt19937 rng(seed);
  for (uint32_t g = 0; g < group_count(f, steps); ++g) {
    std::vector<uint8_t> p(*group_bytes(f, e));
    for (size_t i = 0; i < p.size(); ++i) p[i] = i % 64 < 32 ? uint8_t(rng()) : uint8_t(g);
    w.add_group(p);
  }
  w.commit();
}

}  // namespace pvtc::test
