// Small RAII and error helpers around teem's nrrd library, shared by the NRRD reader and writer.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <teem/nrrd.h>

namespace pvtc::io {

struct NrrdNixer {
  void operator()(Nrrd* n) const { nrrdNix(n); }  // frees the struct, not data we wrapped
};
struct NrrdNuker {
  void operator()(Nrrd* n) const { nrrdNuke(n); }  // frees the struct and the data teem allocated
};
struct NrrdIoFreer {
  void operator()(NrrdIoState* s) const { nrrdIoStateNix(s); }
};
using NrrdWrapped = std::unique_ptr<Nrrd, NrrdNixer>;
using NrrdOwned = std::unique_ptr<Nrrd, NrrdNuker>;
using NrrdIo = std::unique_ptr<NrrdIoState, NrrdIoFreer>;

// Takes teem's accumulated error text (biff) and returns its most specific line, without the
// "[nrrd] function:" prefixes.
std::string take_teem_error();

// Key/value pairs save_nrrd(Animation) records: the original range of the 8-bit codes (SPEC §1) and
// the type the data had before it was normalised.
inline constexpr const char* kKeyRangeMin = "pvtc_range_min";
inline constexpr const char* kKeyRangeMax = "pvtc_range_max";
inline constexpr const char* kKeySourceType = "pvtc_source_type";

}  // namespace pvtc::io
