#include "player/buffer_pool.h"

#include <utility>

namespace pvtc::player {

void BufferPool::reserve(uint32_t count, uint64_t bytes) {
  for (uint32_t i = 0; i < count; ++i) {
    std::vector<uint8_t> b(bytes);  // value-initialised: every page written
    gauge_.add(b.capacity());
    give(std::move(b));
  }
}

std::vector<uint8_t> BufferPool::take() {
  std::lock_guard lock(m_);
  if (pooled_.empty()) return {};
  std::vector<uint8_t> b = std::move(pooled_.back());
  pooled_.pop_back();
  return b;
}

void BufferPool::give(std::vector<uint8_t>&& buffer) {
  if (buffer.capacity() == 0) return;
  std::lock_guard lock(m_);
  pooled_.push_back(std::move(buffer));
}

void BufferPool::grew(uint64_t capacity_before, const std::vector<uint8_t>& buffer) {
  if (buffer.capacity() > capacity_before) gauge_.add(buffer.capacity() - capacity_before);
}

void BufferPool::discard(std::vector<uint8_t>&& buffer) {
  gauge_.sub(buffer.capacity());
  std::vector<uint8_t>().swap(buffer);
}

void BufferPool::free_all() {
  std::lock_guard lock(m_);
  for (auto& b : pooled_) gauge_.sub(b.capacity());
  pooled_.clear();
}

}  // namespace pvtc::player
