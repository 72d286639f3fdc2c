#include "io/teem_support.h"

#include <cstdlib>
#include <vector>

namespace pvtc::io {

std::string take_teem_error() {
  char* text = biffGetDone(NRRD);
  std::string all = text ? text : "";
  std::free(text);
  // biff stacks messages from the outermost caller to the innermost; the last line says what was wrong.
  std::string best;
  size_t start = 0;
  while (start < all.size()) {
    size_t end = all.find('\n', start);
    if (end == std::string::npos) end = all.size();
    std::string line = all.substr(start, end - start);
    start = end + 1;
    if (line.rfind("[nrrd] ", 0) == 0) line.erase(0, 7);
    size_t colon = line.find(": ");
    if (colon != std::string::npos && line.find(' ') > colon) line.erase(0, colon + 2);
    if (!line.empty()) best = line;
  }
  return best.empty() ? "unknown teem error" : best;
}

}  // namespace pvtc::io
