#include "request/encode_request.h"

#include "codec/astc_footprints.h"
#include "codec/profile.h"
#include "codec/quality.h"
#include "util/name_table.h"

namespace pvtc::request {

EncodeOptions encode_options(const EncodeRequest& r) {
  EncodeOptions o;
  switch (parse_or_throw(kFormatFamilies, r.format, "format")) {
    case FormatFamily::Raw:
      o.format = Format::Raw;
      break;
    case FormatFamily::PVTC:
      o.format = Format::PVTC;
      break;
    case FormatFamily::EPVTC:
      o.format = Format::EPVTC;
      break;
    case FormatFamily::Astc:
      o.format = astc_format_or_throw(r.footprint, r.group_steps);
      break;
  }
  o.quality = parse_or_throw(kQualityNames, r.quality, "quality");
  o.profile = profile(r.profile);
  o.ccc = parse_or_throw(kCccNames, r.ccc, "ccc");
  o.even_precision = r.even_precision;
  return o;
}

Stage1 stage1(const EncodeRequest& r) { return parse_or_throw(kStage1Efforts, r.lzo, "lzo"); }

}  // namespace pvtc::request
