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
  std::chrono::steady_clock::time_point last{}, started{};
  std::string last_what;
};

// " 3.2/s, 9 s left" once there is a rate to tell (long work: encodes, range passes), else nothing.
std::string rate_and_eta(uint64_t done, uint64_t total, double seconds) {
  if (done == 0 || seconds < 0.5) return "";
  const double rate = double(done) / seconds;
  char buf[64];
  if (done >= total) {
    std::snprintf(buf, sizeof buf, ", %.3g/s in %.1f s", rate, seconds);
  } else {
    std::snprintf(buf, sizeof buf, ", %.3g/s, %.0f s left", rate, double(total - done) / rate);
  }
  return buf;
}
}  // namespace

Progress terminal_progress() {
  if (!::isatty(STDERR_FILENO)) return {};
  auto bar = std::make_shared<Bar>();
  return [bar](std::string_view what, uint64_t done, uint64_t total) {
    std::lock_guard lock(bar->mutex);
    auto now = std::chrono::steady_clock::now();
    bool finished = done >= total;
    if (!finished && what == bar->last_what && now - bar->last < std::chrono::milliseconds(100)) return;
    if (what != bar->last_what || done == 0) bar->started = now;  // a new task: its rate starts here
    bar->last = now;
    bar->last_what = what;
    double pct = total ? 100.0 * double(done) / double(total) : 100.0;
    const std::string eta = rate_and_eta(done, total, std::chrono::duration<double>(now - bar->started).count());
    std::fprintf(stderr, "\r\033[K%.*s: %5.1f%% (%llu/%llu%s)%s", int(what.size()), what.data(), pct,
                 (unsigned long long)done, (unsigned long long)total, eta.c_str(), finished ? "\n" : "");
    std::fflush(stderr);
  };
}

}  // namespace pvtc::cli
