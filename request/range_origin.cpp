#include "request/range_origin.h"

namespace pvtc::request {

RangeOrigin range_origin(io::RangeSource source, const std::filesystem::path& input) {
  switch (source) {
    case io::RangeSource::Given:
      return RangeOrigin::Given;
    case io::RangeSource::Metadata:
      return RangeOrigin::Metadata;
    case io::RangeSource::Container:
      return ContainerReader::open(input).header().range_origin;
    case io::RangeSource::Scanned:
    case io::RangeSource::Codes:
      break;
  }
  return RangeOrigin::Data;
}

}  // namespace pvtc::request
