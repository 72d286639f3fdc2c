#include "util/isolated.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

using Catch::Matchers::Contains;
using pvtc::ChildWriter;
using pvtc::ParentReader;

namespace {

// The messages a child sent, in order, as (tag, payload).
struct Received {
  std::vector<std::pair<char, std::string>> messages;
  std::function<void(ParentReader&)> reader() {
    return [this](ParentReader& r) {
      char tag;
      uint64_t bytes;
      while (r.next(tag, bytes)) messages.emplace_back(tag, r.read_string(bytes));
    };
  }
};

}  // namespace

TEST_CASE("an isolated child's messages arrive whole and in order, large ones too", "[isolated]") {
  Received got;
  std::string big(12 << 20, '\0');  // several times a pipe's buffer
  for (size_t i = 0; i < big.size(); ++i) big[i] = char(i * 2654435761u >> 24);
  const auto end = pvtc::run_isolated(
      0,
      [&](ChildWriter& w) {
        w.send('a', "first");
        w.send('b', big);
        w.send('c', "");
      },
      got.reader());
  CHECK(end.exited);
  CHECK(end.status == 0);
  REQUIRE(got.messages.size() == 3);
  CHECK(got.messages[0] == std::pair<char, std::string>('a', "first"));
  CHECK(got.messages[1].first == 'b');
  CHECK(got.messages[1].second == big);
  CHECK(got.messages[2] == std::pair<char, std::string>('c', ""));
}

TEST_CASE("an isolated child that aborts is an ending with its signal and what it printed", "[isolated]") {
  Received got;
  const auto end = pvtc::run_isolated(
      0,
      [](ChildWriter& w) {
        w.send('x', "before");
        std::fprintf(stderr, "parser.cxx:591: Assertion `is.good()' failed.\n");
        std::abort();
      },
      got.reader());
  CHECK_FALSE(end.exited);
  CHECK(end.status == SIGABRT);
  CHECK(end.output == "parser.cxx:591: Assertion `is.good()' failed.");
  CHECK_THAT(end.describe(), Contains("SIGABRT") && Contains("Assertion `is.good()' failed."));
  REQUIRE(got.messages.size() == 1);  // what it sent before it stopped still arrives
}

TEST_CASE("an isolated child's exit status, printing and escaping exceptions", "[isolated]") {
  Received got;
  auto end = pvtc::run_isolated(
      0,
      [](ChildWriter&) {
        std::printf("to stdout\n");
        std::fflush(stdout);
        _exit(3);
      },
      got.reader());
  CHECK(end.exited);
  CHECK(end.status == 3);
  CHECK(end.output == "to stdout");  // captured, not on this process's stdout
  CHECK(end.describe() == "exit status 3: to stdout");
  end = pvtc::run_isolated(
      0, [](ChildWriter&) { throw std::runtime_error("escaped"); }, got.reader());
  CHECK(end.exited);
  CHECK(end.status == 125);
}

TEST_CASE("an isolated child's memory is bounded, and grows by what it expects", "[isolated]") {
  const uint64_t gib = uint64_t(1) << 30;
  auto try_allocate = [&](bool expect) {
    Received got;
    pvtc::run_isolated(
        64 << 20,
        [&](ChildWriter& w) {
          if (expect) pvtc::expect_memory(2 * gib);
          try {
            std::vector<char> v(gib);  // touched: zero-filled
            w.send('A', "allocated");
          } catch (const std::bad_alloc&) {
            w.send('N', "refused");
          }
        },
        got.reader());
    return got.messages.empty() ? '-' : got.messages[0].first;
  };
  // Under AddressSanitizer the allocator ends the child instead of throwing: no 'A' either way.
  CHECK(try_allocate(false) != 'A');
  CHECK(try_allocate(true) == 'A');
  // Outside a child, expect_memory changes nothing.
  pvtc::expect_memory(gib);
}

TEST_CASE("a parent that throws kills and reaps its isolated child", "[isolated]") {
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(pvtc::run_isolated(
                        0,
                        [](ChildWriter& w) {
                          w.send('x', "one");
                          for (;;) ::pause();  // would never end by itself
                        },
                        [](ParentReader& r) {
                          char tag;
                          uint64_t bytes;
                          r.next(tag, bytes);
                          throw std::runtime_error("the parent gave up");
                        }),
                    "the parent gave up");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
}

TEST_CASE("isolation is on by default and can be switched off", "[isolated]") {
  CHECK(pvtc::isolation_enabled());
  pvtc::set_isolation(false);
  CHECK_FALSE(pvtc::isolation_enabled());
  pvtc::set_isolation(true);
}

TEST_CASE("an isolated child killed while it sends ends the parent's reading, and its ending says so", "[isolated]") {
  const auto end = pvtc::run_isolated(
      0,
      [](ChildWriter& w) {
        const std::string big(64 << 20, 'v');
        std::thread([] {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          std::raise(SIGKILL);
        }).detach();
        w.send('x', big);  // blocks on the full pipe until the kill
      },
      [](ParentReader& r) {
        char tag;
        uint64_t bytes;
        REQUIRE(r.next(tag, bytes));
        CHECK(bytes == uint64_t(64) << 20);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        std::string s(bytes, '\0');
        r.read(s.data(), bytes);  // ends early: the stream is cut
        FAIL("the whole message arrived");
      });
  CHECK_FALSE(end.exited);
  CHECK(end.status == SIGKILL);
}

TEST_CASE("an isolated session's child answers requests until they end, then exits", "[isolated]") {
  pvtc::IsolatedSession session(0, [](ParentReader& requests, ChildWriter& w) {
    char tag;
    uint64_t bytes;
    while (requests.next(tag, bytes)) w.send(char(tag + 1), requests.read_string(bytes) + "!");
    w.send('z', "end");
  });
  for (const char* text : {"one", "two", "three"}) {
    session.request('a', text, std::strlen(text));
    char tag;
    uint64_t bytes;
    REQUIRE(session.replies().next(tag, bytes));
    CHECK(tag == 'b');
    CHECK(session.replies().read_string(bytes) == std::string(text) + "!");
  }
  const auto end = session.finish();  // what the child sent after its requests ended is read and dropped
  CHECK(end.exited);
  CHECK(end.status == 0);
}
