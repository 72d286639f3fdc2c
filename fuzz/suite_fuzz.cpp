// The conformance-suite JSON reader (conform/suite.h) on arbitrary text, and the case-name glob matcher
// on the names it accepted.
#include <cstdint>
#include <string_view>

#include "conform/suite.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  pvtc::fuzz::expect_clean([&] {
    pvtc::conform::Suite s = pvtc::conform::parse_suite(text, "fuzz input");
    for (const auto& c : s.cases) pvtc::conform::matches(c.name, c.name);
  });
  return 0;
}
