#include "request/raw_request.h"

#include <sstream>

#include "codec/volume.h"
#include "util/error.h"
#include "util/name_table.h"

namespace pvtc::request {
namespace {

// "AxBxC" (separator 'x') or "A,B,C" (',') as three values; nullopt for anything else.
template <typename T>
std::optional<std::array<T, 3>> three(const std::string& s, char separator) {
  std::array<T, 3> v{};
  char c1 = 0, c2 = 0, rest = 0;
  std::istringstream in(s);
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != separator || c2 != separator || (in >> rest))
    return std::nullopt;
  return v;
}

}  // namespace

io::RawLayout raw_layout(const RawRequest& r) {
  io::RawLayout raw;
  if (r.extent.empty()) throw FieldError("a raw input needs {raw_extent} XxYxZ");
  const auto e = three<uint32_t>(r.extent, 'x');
  if (!e) throw FieldError("{raw_extent} wants XxYxZ (e.g. 128x128x128), not '" + r.extent + "'");
  raw.extent = {(*e)[0], (*e)[1], (*e)[2]};
  raw.type = parse_or_throw(kVoxelTypeNames, r.type, "raw_type");
  raw.steps = r.steps;
  const auto sp = three<double>(r.spacing, ',');
  if (!sp) throw FieldError("{raw_spacing} wants X,Y,Z (e.g. 1,1,2.5), not '" + r.spacing + "'");
  raw.spacing = {(*sp)[0], (*sp)[1], (*sp)[2]};
  raw.header_bytes = r.header_bytes;
  raw.big_endian = r.big_endian;
  return raw;
}

}  // namespace pvtc::request
