// Where an encode's range came from, in the container's words (RangeOrigin, recorded in the header's flags):
// io/ knows how the stream found it (io::RangeSource), container/ only what the file records, so `pvtc encode`
// and pvtc.encode() map one to the other here.
#pragma once

#include <filesystem>

#include "container/container.h"
#include "io/animation_stream.h"

namespace pvtc::request {

// The range pass and 8-bit codes are the data's own (Data, what every version-1 file means); --range is Given;
// the file's attributes are Metadata. A container input keeps the origin its own header records, as it keeps
// its range; `input` is that container.
RangeOrigin range_origin(io::RangeSource source, const std::filesystem::path& input);

}  // namespace pvtc::request
