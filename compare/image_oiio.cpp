// read_image() and write_image() through OpenImageIO, for the formats other than PNG (compare/image_module.h).
#include "compare/image_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

#include "compare/image_codes.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pvtc::compare {

namespace fs = std::filesystem;

namespace {

OIIO::TypeDesc oiio_type(SampleType t) {
  switch (t) {
    case SampleType::u8:
      return OIIO::TypeDesc::UINT8;
    case SampleType::u16:
      return OIIO::TypeDesc::UINT16;
    case SampleType::f16:
      return OIIO::TypeDesc::HALF;
    case SampleType::f32:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

std::string or_unknown(std::string msg) { return msg.empty() ? std::string("unknown OpenImageIO error") : msg; }

template <typename T>
void read_integers(OIIO::ImageInput& in, const fs::path& path, Image& img, OIIO::TypeDesc type) {
  std::vector<T> buf(img.samples().size());
  if (!in.read_image(0, 0, 0, img.channels(), type, buf.data()))
    throw FileError(path, "cannot read the pixels: " + or_unknown(in.geterror()));
  std::copy(buf.begin(), buf.end(), img.samples().begin());
}

}  // namespace

Image read_image_oiio(const fs::path& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the stored values, never premultiplied on read
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw FileError(path, "cannot read as an image: " + or_unknown(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth > 1)
    throw FileError(path, "is a volume image (depth " + std::to_string(spec.depth) + "); only 2D images are compared");
  if (spec.width <= 0 || spec.height <= 0) throw FileError(path, "has no pixels");
  if (spec.nchannels < 1 || spec.nchannels > 4)
    throw FileError(path,
                    "has " + std::to_string(spec.nchannels) + " channels; images of 1 to 4 channels are compared");

  SampleType type = SampleType::f32;
  if (spec.format == OIIO::TypeDesc::UINT8)
    type = SampleType::u8;
  else if (spec.format == OIIO::TypeDesc::UINT16)
    type = SampleType::u16;
  else if (spec.format == OIIO::TypeDesc::HALF)
    type = SampleType::f16;

  Image img;
  try {
    img = Image(spec.width, spec.height, spec.nchannels, type);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("unusable size: ") + e.what());
  }
  switch (type) {
    case SampleType::u8:
      read_integers<uint8_t>(*in, path, img, OIIO::TypeDesc::UINT8);
      break;
    case SampleType::u16:
      read_integers<uint16_t>(*in, path, img, OIIO::TypeDesc::UINT16);
      break;
    case SampleType::f16:
    case SampleType::f32:
      if (!in->read_image(0, 0, 0, img.channels(), OIIO::TypeDesc::FLOAT, img.samples().data()))
        throw FileError(path, "cannot read the pixels: " + or_unknown(in->geterror()));
      break;
  }
  in->close();
  return img;
}

void write_image_oiio(const fs::path& path, const ConstImageView& image, SampleType file_type) {
  // The plugin is chosen from the real name's extension. Where it can, it encodes into memory and AtomicFile
  // writes the bytes, checking every write: OIIO 2.4's PNG writer ignores a failed write, so writing the file
  // itself committed a truncated image with exit 0 on a full disk (tests/fault/disk_full.sh). A plugin without
  // I/O proxies writes AtomicFile's temporary by name. On any failure AtomicFile removes the temporary, after
  // the plugin has let go of it (declared first, destroyed last), and the real name keeps its earlier file.
  AtomicFile file(path);
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw FileError(path, "no image format for this file name: " + or_unknown(OIIO::geterror()));
  OIIO::ImageSpec spec(image.width, image.height, image.channels, oiio_type(file_type));
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store the values as given, never divided by alpha

  std::vector<uint8_t> b8;
  std::vector<uint16_t> b16;
  std::vector<float> bf;
  const void* data = nullptr;
  OIIO::TypeDesc data_type;
  if (file_type == SampleType::u8) {
    b8 = to_integers<uint8_t>(image, 255.0);
    data = b8.data(), data_type = OIIO::TypeDesc::UINT8;
  } else if (file_type == SampleType::u16) {
    b16 = to_integers<uint16_t>(image, 65535.0);
    data = b16.data(), data_type = OIIO::TypeDesc::UINT16;
  } else {
    bf = to_unit_floats(image);
    data = bf.data(), data_type = OIIO::TypeDesc::FLOAT;
  }

  const bool in_memory = out->supports("ioproxy") && out->set_ioproxy(&memory);
  if (!out->open(in_memory ? path.string() : file.temporary().string(), spec))
    throw FileError(path, "cannot write: " + or_unknown(out->geterror()));
  if (!out->write_image(data_type, data))
    throw FileError(path, "cannot write the pixels: " + or_unknown(out->geterror()));
  if (!out->close()) throw FileError(path, "cannot finish writing: " + or_unknown(out->geterror()));
  if (in_memory) file.write(encoded.data(), encoded.size());
  file.commit();
}

}  // namespace pvtc::compare
