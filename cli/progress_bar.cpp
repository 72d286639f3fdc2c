#include "cli/progress_bar.h"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

namespace pvtc::cli {

namespace {
struct Bar {
  std::mutex mutex;
  std::chrono::steady_clock::time_point last{};
  std::string last_what;
};
}  // namespace

Progress terminal_progress() {
  if (!::isatty(STDERR_FILENO)) return {};
  auto bar = std::make_shared<Bar>();
  return [bar](std::string_view what, uint64_t done, uint64_t total) {
    std::lock_guard lock(bar->mutex);
    auto now = std::chrono::steady_clock::now();
    bool finished = done >= total;
    if (!finished && what == bar->last_what && now - bar->last < std::chrono::milliseconds(100)) return;
    bar->last = now;
    bar->last_what = what;
    double pct = total ? 100.0 * double(done) / double(total) : 100.0;
    std::fprintf(stderr, "\r\033[K%.*s: %5.1f%% (%llu/%llu)%s", int(what.size()), what.data(), pct,
                 (unsigned long long)done, (unsigned long long)total, finished ? "\n" : "");
    std::fflush(stderr);
  };
}

}  // namespace pvtc::cli
