#include "compare/thresholds.h"

namespace pvtc::compare {

std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "PASS";
    case Verdict::warning:
      return "WARNING";
    case Verdict::failure:
      return "FAILURE";
  }
  return "?";
}

Verdict judge(const Thresholds& t, uint64_t pixels, uint64_t n_warn, uint64_t n_fail, double max_error) {
  // The allowed counts are compared as reals, as idiff does: 1 failing pixel of 100 passes failpercent 1.
  if (double(n_fail) > t.fail_percent / 100.0 * double(pixels) || max_error > t.hard_fail) return Verdict::failure;
  if (double(n_warn) > t.warn_percent / 100.0 * double(pixels) || max_error > t.hard_warn) return Verdict::warning;
  return Verdict::pass;
}

}  // namespace pvtc::compare
