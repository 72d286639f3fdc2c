// A thread-safe count of bytes held, with its high-water mark: how the player shows that its staging
// memory is bounded whatever the number of steps.
#pragma once

#include <atomic>
#include <cstdint>

namespace pvtc::player {

class ByteGauge {
 public:
  void add(uint64_t n);
  void sub(uint64_t n) { now_.fetch_sub(n, std::memory_order_relaxed); }
  uint64_t now() const { return now_.load(std::memory_order_relaxed); }
  uint64_t peak() const { return peak_.load(std::memory_order_relaxed); }

 private:
  std::atomic<uint64_t> now_{0}, peak_{0};
};

}  // namespace pvtc::player
