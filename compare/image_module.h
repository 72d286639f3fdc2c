// compare/ internal: the OpenImageIO module (util/module.h, compare/image_oiio.cpp). PNG files are read and
// written in-process with libpng (compare/png_io.h); every other image format goes through OpenImageIO,
// whose 260 shared libraries are loaded only when a command meets such a file.
#pragma once

#include <filesystem>

#include "compare/image.h"

namespace pvtc::compare {

// For `pvtc formats`: the module's name and what it handles.
inline constexpr const char* kImageModuleName = "image";
inline constexpr const char* kImageModuleFormats = "images other than PNG: OpenEXR, TIFF, ... (OpenImageIO)";

struct ImageModule {
  Image (*read)(const std::filesystem::path&);
  void (*write)(const std::filesystem::path&, const ConstImageView&, SampleType);
};

const ImageModule& image_module();  // throws pvtc::ModuleError if the module cannot be loaded

// The module's functions (image_oiio.cpp): read_image() and write_image() of compare/image_io.h, through
// OpenImageIO, for any format its plugins handle.
Image read_image_oiio(const std::filesystem::path& path);
void write_image_oiio(const std::filesystem::path& path, const ConstImageView& image, SampleType file_type);

}  // namespace pvtc::compare
