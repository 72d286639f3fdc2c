#include "player/byte_gauge.h"

namespace pvtc::player {

void ByteGauge::add(uint64_t n) {
  const uint64_t v = now_.fetch_add(n, std::memory_order_relaxed) + n;
  uint64_t p = peak_.load(std::memory_order_relaxed);
  while (v > p && !peak_.compare_exchange_weak(p, v, std::memory_order_relaxed)) {
  }
}

}  // namespace pvtc::player
