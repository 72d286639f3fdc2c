// Progress reporting from long library work (generation, encoding, conformance runs) without the
// libraries knowing about terminals: they call a Progress, the CLI decides how to show it.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

namespace pvtc {

// done of total units of the task named `what` are finished. Must be cheap and thread-safe to call.
using Progress = std::function<void(std::string_view what, uint64_t done, uint64_t total)>;

inline void report(const Progress& p, std::string_view what, uint64_t done, uint64_t total) {
  if (p) p(what, done, total);
}

}  // namespace pvtc
