// Wall-clock laps for the stage times the commands print.
#pragma once

#include <chrono>

namespace pvtc::cli {

// Each call to lap() returns the milliseconds since the previous one (or construction).
class Laps {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace pvtc::cli
