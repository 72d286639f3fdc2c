#include <cstdio>

#include "codec/format.h"

int main() {
  // Prints a fact from the installed format table, so the test sees the library really linked.
  std::printf("%u\n", pvtc::format_info(pvtc::Format::EPVTC).block_bytes);
  return 0;
}
