// compare/ internal: PNG files in-process through libpng, for compare/image_io.h. Samples are stored and read
// as they are: no gamma or colour conversion, alpha never premultiplied, palette and tRNS expanded to
// RGB(A), grey below 8 bits widened to 8. 8-bit files read as u8, 16-bit ones as u16.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "compare/image.h"

namespace pvtc::compare {

// Whether the file starts with the PNG signature (false if it cannot be read).
bool is_png_file(const std::filesystem::path& path);
// Whether the name ends in .png (any case): write_image() writes PNG for those.
bool has_png_extension(const std::filesystem::path& path);

// Throws FileError naming the file.
Image read_png(const std::filesystem::path& path);

// The PNG file's bytes: 16-bit samples for u16, 8-bit for every other type (rounded to nearest, clamped), as
// OpenImageIO's PNG plugin, which wrote them before, stores half and float.
// `path` is for messages only.
std::vector<uint8_t> encode_png(const std::filesystem::path& path, const ConstImageView& image, SampleType file_type);
// The same for GL's RGBA8 pixels (row 0 at the bottom), straight from those bytes: what image_from_gl_rgba8()
// and encode_png() give, without the float image between them.
std::vector<uint8_t> encode_png_rgba8(const std::filesystem::path& path, std::span<const uint8_t> rgba, int width,
                                      int height);

}  // namespace pvtc::compare
