#include "player/staging_ring.h"

#include <algorithm>
#include <stdexcept>

namespace pvtc::player {

StagingRing::StagingRing(uint32_t slots, uint64_t first) : slots_(slots), released_(first), acquired_max_(first) {
  if (slots == 0) throw std::invalid_argument("StagingRing: at least one slot");
}

bool StagingRing::acquire(uint64_t n) {
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return closed_ || n < released_ + slots_.size(); });
  if (closed_) return false;
  acquired_max_ = std::max(acquired_max_, n + 1);
  // Slots in use: every load from released_ up to the highest acquired one.
  high_water_ = std::max<uint32_t>(high_water_, uint32_t(acquired_max_ - released_));
  return true;
}

void StagingRing::publish(uint64_t n, StagedGroup g) {
  {
    std::lock_guard lock(m_);
    Slot& s = slots_[n % slots_.size()];
    s.group = std::move(g);
    s.ready = true;
  }
  cv_.notify_all();
}

bool StagingRing::take(uint64_t n, StagedGroup& out) {
  std::unique_lock lock(m_);
  Slot& s = slots_[n % slots_.size()];
  cv_.wait(lock, [&] { return closed_ || s.ready; });
  if (!s.ready) return false;
  out = std::move(s.group);
  s.group = {};
  return true;
}

void StagingRing::release(uint64_t n) {
  {
    std::lock_guard lock(m_);
    slots_[n % slots_.size()].ready = false;
    released_ = std::max(released_, n + 1);
  }
  cv_.notify_all();
}

void StagingRing::close() {
  {
    std::lock_guard lock(m_);
    closed_ = true;
  }
  cv_.notify_all();
}

uint64_t StagingRing::drop_all() {
  std::lock_guard lock(m_);
  uint64_t bytes = 0;
  for (Slot& s : slots_) {
    bytes += s.group.payload.capacity();
    s.group = {};
    s.ready = false;
  }
  return bytes;
}

uint32_t StagingRing::high_water() const {
  std::lock_guard lock(m_);
  return high_water_;
}

}  // namespace pvtc::player
