// The raw importer's option and size handling: the option values `pvtc import` parses (--raw-size,
// --raw-type, --raw-endian, --raw-steps, --raw-header, --spacing) come from the input's first six lines,
// the rest of the input is the file; then the real load path as `pvtc import` runs it (io::load_animation
// with a raw layout).
//
//   16x16x1\nuint8\nlittle\n1\n0\n1,1,1\n<256 bytes>
#include <charconv>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_support.h"
#include "io/load.h"
#include "io/options.h"

namespace {

// The next line of `rest` (without its '\n'), or false when there is none.
bool next_line(std::string_view& rest, std::string_view& line) {
  size_t nl = rest.find('\n');
  if (nl == std::string_view::npos) return false;
  line = rest.substr(0, nl);
  rest.remove_prefix(nl + 1);
  return true;
}

// CLI11 rejects an integer option that does not parse whole; the fuzz target does the same.
template <typename T>
bool parse_int(std::string_view s, T& out) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::string_view size_s, type_s, endian_s, steps_s, header_s, spacing_s;
  if (!next_line(rest, size_s) || !next_line(rest, type_s) || !next_line(rest, endian_s) || !next_line(rest, steps_s) ||
      !next_line(rest, header_s) || !next_line(rest, spacing_s))
    return 0;
  auto extent = pvtc::io::parse_extent(size_s);
  auto type = pvtc::io::parse_voxel_type(type_s);
  auto spacing = spacing_s.empty() ? pvtc::Spacing3{} : pvtc::io::parse_spacing(spacing_s);
  pvtc::io::RawLayout raw;
  if (!extent || !type || !spacing || !parse_int(steps_s, raw.steps) || !parse_int(header_s, raw.header_bytes))
    return 0;  // `pvtc import` stops at the option with a usage error
  raw.extent = *extent;
  raw.type = *type;
  raw.big_endian = endian_s == "big";
  raw.spacing = *spacing;

  auto path = pvtc::fuzz::write_scratch("input.raw", reinterpret_cast<const uint8_t*>(rest.data()), rest.size());
  pvtc::io::LoadOptions opt;
  opt.raw = raw;
  pvtc::fuzz::expect_clean([&] { pvtc::io::load_animation(path, opt); });
  return 0;
}
