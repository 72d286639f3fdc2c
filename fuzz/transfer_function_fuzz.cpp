// The transfer-function JSON reader (reference/transfer_function.h) on arbitrary text, then the table
// built from whatever it accepted (tabulate() must cope with every function the parser lets through).
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_support.h"
#include "reference/transfer_function.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  pvtc::fuzz::expect_clean([&] {
    pvtc::reference::TransferFunction tf = pvtc::reference::parse_transfer_function(text, "fuzz input");
    pvtc::reference::tabulate(tf);
  });
  return 0;
}
