// Staging buffers recycled between the loader threads and the GL thread. A new 1–16 MiB vector per group
// costs zeroing, page faults and, once freed, an munmap whose TLB shootdown stalls every other thread of
// the process: with two loaders that made cold raw reads about 3× slower on this project's VM
// (docs/bench-player.md). The pool keeps what it is given, so after the first few groups no staging memory
// is allocated at all. Every buffer's capacity, pooled or in use, stays counted in the gauge until it is
// freed, so the gauge's peak is the staging memory the play really held.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "player/byte_gauge.h"

namespace pvtc::player {

class BufferPool {
 public:
  explicit BufferPool(ByteGauge& gauge) : gauge_(gauge) {}
  ~BufferPool() { free_all(); }
  BufferPool(const BufferPool&) = delete;
  BufferPool& operator=(const BufferPool&) = delete;

  // Pools `count` buffers of `bytes` bytes, each written once so that its pages are faulted in now and
  // not while the play is timed: on this project's VM a first touch costs 11–15 µs per 4 KiB page, so a
  // fresh 2 MiB buffer took 7.5 ms, eight times the direct read that fills it (docs/player.md).
  void reserve(uint32_t count, uint64_t bytes);
  // A pooled buffer (of any size, to be resized by the caller), or an empty one.
  std::vector<uint8_t> take();
  void give(std::vector<uint8_t>&& buffer);
  // After a buffer taken from the pool was resized: counts any growth of its capacity.
  void grew(uint64_t capacity_before, const std::vector<uint8_t>& buffer);
  // Frees a buffer that will not come back (subtracting its capacity), or every pooled one.
  void discard(std::vector<uint8_t>&& buffer);
  void free_all();

 private:
  ByteGauge& gauge_;
  std::mutex m_;
  std::vector<std::vector<uint8_t>> pooled_;
};

}  // namespace pvtc::player
