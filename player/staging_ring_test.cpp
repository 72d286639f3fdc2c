#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "player/byte_gauge.h"
#include "player/staging_ring.h"

using namespace pvtc::player;

TEST_CASE("the ring hands loads over in order, however many producers fill them", "[player]") {
  const uint64_t loads = 200;
  StagingRing ring(3);
  std::atomic<uint64_t> next{0};
  std::vector<std::thread> producers;
  for (int i = 0; i < 4; ++i)
    producers.emplace_back([&] {
      for (;;) {
        const uint64_t n = next.fetch_add(1);
        if (n >= loads || !ring.acquire(n)) return;
        StagedGroup g;
        g.group = uint32_t(n);
        g.payload.assign(16, uint8_t(n));
        ring.publish(n, std::move(g));
      }
    });
  for (uint64_t n = 0; n < loads; ++n) {
    StagedGroup g;
    REQUIRE(ring.take(n, g));
    CHECK(g.group == n);
    CHECK(g.payload == std::vector<uint8_t>(16, uint8_t(n)));
    ring.release(n);
  }
  for (auto& t : producers) t.join();
  CHECK(ring.high_water() >= 1);
  CHECK(ring.high_water() <= 3);
}

TEST_CASE("close() wakes a producer waiting for a slot and a consumer waiting for a load", "[player]") {
  StagingRing ring(1);
  REQUIRE(ring.acquire(0));
  std::atomic<int> woken{0};
  std::thread producer([&] { woken += ring.acquire(1) ? 0 : 1; });  // slot 0 is still in use
  std::thread consumer([&] {
    StagedGroup g;
    woken += ring.take(0, g) ? 0 : 1;  // load 0 is never published
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ring.close();
  producer.join();
  consumer.join();
  CHECK(woken == 2);
}

TEST_CASE("a slot is reused only after the consumer released the load before it", "[player]") {
  StagingRing ring(2);
  REQUIRE(ring.acquire(0));
  REQUIRE(ring.acquire(1));
  std::atomic<bool> got{false};
  std::thread producer([&] { got = ring.acquire(2); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK_FALSE(got);
  ring.publish(0, {});
  StagedGroup g;
  REQUIRE(ring.take(0, g));
  CHECK_FALSE(got);  // taken, not yet released
  ring.release(0);
  producer.join();
  CHECK(got);
  CHECK(ring.high_water() == 2);
}

TEST_CASE("the byte gauge keeps its high-water mark", "[player]") {
  ByteGauge g;
  g.add(10);
  g.add(5);
  g.sub(12);
  g.add(4);
  CHECK(g.now() == 7);
  CHECK(g.peak() == 15);
}
