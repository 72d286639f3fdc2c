// Reading and writing images: PNG (8/16-bit) in-process through libpng, every other format (OpenEXR
// half/float, TIFF, ... whatever the installed OIIO plugins handle) through OpenImageIO in a module loaded
// on first use (compare/image_module.h). Samples are taken as stored: alpha is never premultiplied or
// divided out (OIIO's "oiio:UnassociatedAlpha" on both read and write), and no colour conversion is applied.
// Errors are pvtc::FileError naming the file. Writes are atomic (util/atomic_file.h): the file goes to a
// temporary name beside the target and is renamed into place only once complete.
#pragma once

#include <filesystem>
#include <span>

#include "compare/image.h"

namespace pvtc::compare {

// The first subimage of a 2D file with 1 to 4 channels. 8- and 16-bit unsigned files keep their code values
// (SampleType u8/u16), half files are recorded as f16, everything else is read as float (f32).
Image read_image(const std::filesystem::path& path);

// Writes `image` as samples of type `file_type` (converted from the view's code values: integer types are
// rounded to nearest and clamped). The format follows the extension; a plugin that cannot store the type
// picks the nearest it can (PNG stores half and float as 8-bit, as OpenImageIO's PNG plugin always has).
void write_image(const std::filesystem::path& path, const ConstImageView& image, SampleType file_type);
inline void write_image(const std::filesystem::path& path, const ConstImageView& image) {
  write_image(path, image, image.type);
}
// Before the work that makes an image for `path`: FileError when its directory does not exist (or is not a
// directory), ModuleError (util/module.h) when its format needs the image module and that cannot be loaded —
// so that a long render does not end in an error it could have given at once.
void check_image_output(const std::filesystem::path& path);

// A frame as both renderers return it (RGBA8, row 0 at the bottom): write_image(image_from_gl_rgba8(...)),
// with PNG encoded from the bytes themselves.
void write_gl_rgba8(const std::filesystem::path& path, std::span<const uint8_t> rgba, int width, int height);

}  // namespace pvtc::compare
