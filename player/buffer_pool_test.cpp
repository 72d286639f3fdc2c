#include "player/buffer_pool.h"

#include <catch2/catch.hpp>

using namespace pvtc::player;

TEST_CASE("the buffer pool hands back what it was given and counts every buffer's capacity until freed", "[player]") {
  ByteGauge gauge;
  {
    BufferPool pool(gauge);
    std::vector<uint8_t> a = pool.take();
    CHECK(a.capacity() == 0);  // nothing pooled yet
    const uint64_t before = a.capacity();
    a.resize(1000);
    pool.grew(before, a);
    CHECK(gauge.now() == a.capacity());
    const uint8_t* memory = a.data();
    const uint64_t cap = a.capacity();
    pool.give(std::move(a));
    CHECK(gauge.now() == cap);  // pooled memory is still held

    std::vector<uint8_t> b = pool.take();
    CHECK(b.data() == memory);  // the same memory, not a new allocation
    const uint64_t b_before = b.capacity();
    b.resize(500);  // shrinking keeps the capacity: nothing to count
    pool.grew(b_before, b);
    CHECK(gauge.now() == cap);
    b.resize(5000);
    pool.grew(b_before, b);
    CHECK(gauge.now() == b.capacity());
    CHECK(gauge.peak() == b.capacity());
    pool.discard(std::move(b));
    CHECK(gauge.now() == 0);

    std::vector<uint8_t> c(64);
    gauge.add(c.capacity());
    pool.give(std::move(c));
    pool.give(std::vector<uint8_t>());  // an empty buffer is not pooled
    std::vector<uint8_t> e = pool.take();
    CHECK(e.capacity() == 64);
    CHECK(pool.take().capacity() == 0);
    pool.discard(std::move(e));
    std::vector<uint8_t> d(32);
    gauge.add(d.capacity());
    pool.give(std::move(d));
  }
  CHECK(gauge.now() == 0);  // the destructor freed the pooled 32-byte buffer
}

TEST_CASE("reserved buffers are pooled at their full size and counted from the start", "[player]") {
  ByteGauge gauge;
  BufferPool pool(gauge);
  pool.reserve(3, 4096);
  CHECK(gauge.now() >= 3 * 4096);
  const uint64_t held = gauge.now();
  std::vector<std::vector<uint8_t>> taken;
  for (int i = 0; i < 3; ++i) {
    std::vector<uint8_t> b = pool.take();
    CHECK(b.size() == 4096);
    const uint64_t before = b.capacity();
    b.resize(4000);  // a group no larger than reserved costs nothing more
    pool.grew(before, b);
    taken.push_back(std::move(b));
  }
  CHECK(gauge.now() == held);
  CHECK(pool.take().capacity() == 0);  // exactly three were made
  for (auto& b : taken) pool.discard(std::move(b));
  CHECK(gauge.now() == 0);
}
