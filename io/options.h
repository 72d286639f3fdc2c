// Parsing of the option values the importers and generators take on the command line: sizes "XxYxZ",
// voxel types, spacings "X,Y,Z". nullopt for anything malformed, so callers can say which option was bad.
#pragma once

#include <optional>
#include <string_view>

#include "codec/volume.h"

namespace pvtc::io {

// "104x129x129": three positive integers that fit 32 bits, separated by 'x'.
std::optional<Extent3> parse_extent(std::string_view text);
// "uint8", "int16", "uint16", "float32", "float64" (also "float", "double", "u8", ...).
std::optional<VoxelType> parse_voxel_type(std::string_view text);
// "1,1,2.5": three positive finite numbers separated by commas.
std::optional<Spacing3> parse_spacing(std::string_view text);

}  // namespace pvtc::io
