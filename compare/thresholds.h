// Pass / warn / fail thresholds in the manner of OpenImageIO's idiff, in the metrics' unit (1/255 of full
// scale, an 8-bit LSB). A sample "fails" when its absolute difference is strictly greater than `fail`; a pixel
// fails when any of its channels does (the same for warn). The verdict:
//   FAILURE  if failing pixels > fail_percent % of all pixels, or the max error > hard_fail;
//   WARNING  otherwise, if warning pixels > warn_percent %, or the max error > hard_warn;
//   PASS     otherwise.
// The defaults make any difference at all a FAILURE (the project's renderers are meant to be bit-exact);
// the CLI prints them from these initialisers.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

namespace pvtc::compare {

struct Thresholds {
  double fail = 0.0;          // per-sample absolute difference above which a pixel fails
  double fail_percent = 0.0;  // failing pixels allowed, in percent of all pixels
  double hard_fail = std::numeric_limits<double>::infinity();  // any one sample above this fails the image
  double warn = 0.0;
  double warn_percent = 0.0;
  double hard_warn = std::numeric_limits<double>::infinity();
};

enum class Verdict : uint8_t { pass, warning, failure };

std::string_view verdict_name(Verdict v);  // "PASS", "WARNING", "FAILURE"

// The verdict for `n_fail` / `n_warn` pixels over the thresholds out of `pixels`, and the max sample error.
Verdict judge(const Thresholds& t, uint64_t pixels, uint64_t n_warn, uint64_t n_fail, double max_error);

}  // namespace pvtc::compare
