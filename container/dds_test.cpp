#include "container/dds.h"

#include <OpenImageIO/imageio.h>

#include <catch2/catch.hpp>

#include "codec/group_codec.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/endian.h"

using namespace pvtc;

namespace {

uint32_t u32(const std::vector<uint8_t>& b, size_t at) { return load_le32(b.data() + at); }
uint32_t fourcc(const char* s) { return load_le32(reinterpret_cast<const uint8_t*>(s)); }

// A BC1 block whose every texel decodes exactly, in every decoder, to endpoint E0 (4-colour mode, code 0).
std::vector<uint8_t> constant_bc1(uint16_t c0) { return {uint8_t(c0), uint8_t(c0 >> 8), 0, 0, 0, 0, 0, 0}; }

std::vector<uint8_t> repeat(const std::vector<uint8_t>& block, uint64_t total) {
  std::vector<uint8_t> out;
  while (out.size() < total) out.insert(out.end(), block.begin(), block.end());
  return out;
}

// What OpenImageIO makes of a DDS file: its header fields and the texels of the first slice as 8-bit
// channels. (OpenImageIO 2.4.7 reports a volume's depth but decodes only slice 0; the slices after it read
// as zeros, so only slice 0 is compared.)
struct OiioImage {
  int width = 0, height = 0, depth = 0, channels = 0;
  std::string compression, texture_format;
  std::vector<uint8_t> texels;  // slice 0
};
OiioImage read_with_oiio(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  REQUIRE(in);
  const OIIO::ImageSpec& spec = in->spec();
  OiioImage img{spec.width,
                spec.height,
                spec.depth,
                spec.nchannels,
                spec.get_string_attribute("compression"),
                spec.get_string_attribute("textureformat"),
                {}};
  img.texels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  REQUIRE(in->read_scanlines(0, 0, 0, spec.height, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, img.texels.data()));
  in->close();
  return img;
}

}  // namespace

TEST_CASE("PVTC groups export as a legacy DDS volume with FourCC DXT1", "[dds]") {
  Extent3 e{6, 5, 3};  // not a multiple of 4: the header holds the true size, the blocks the padded one
  std::vector<uint8_t> payload(*group_bytes(Format::PVTC, e));
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i * 13);
  auto f = dds_file(Format::PVTC, e, payload);
  REQUIRE(f.size() == 128 + payload.size());
  CHECK(u32(f, 0) == fourcc("DDS "));
  CHECK(u32(f, 4) == 124);
  CHECK(u32(f, 8) == (0x1 | 0x2 | 0x4 | 0x1000 | 0x20000 | 0x80000 | 0x800000));  // ...LINEARSIZE | DEPTH
  CHECK(u32(f, 12) == 5);                                                         // height
  CHECK(u32(f, 16) == 6);                                                         // width
  CHECK(u32(f, 20) == 2 * 2 * 8);  // linear size of one slice: 2x2 blocks of 8 bytes
  CHECK(u32(f, 24) == 3);          // depth
  CHECK(u32(f, 28) == 1);          // one mip level
  CHECK(u32(f, 76) == 32);
  CHECK(u32(f, 80) == 0x4);  // DDPF_FOURCC
  CHECK(u32(f, 84) == fourcc("DXT1"));
  CHECK(u32(f, 108) == (0x1000 | 0x8));  // TEXTURE | COMPLEX
  CHECK(u32(f, 112) == 0x200000);        // DDSCAPS2_VOLUME
  CHECK(std::equal(payload.begin(), payload.end(), f.begin() + 128));
}

TEST_CASE("E-PVTC groups export with FourCC DXT3 and 16-byte blocks", "[dds]") {
  Extent3 e{8, 4, 2};
  std::vector<uint8_t> payload(*group_bytes(Format::EPVTC, e));
  auto f = dds_file(Format::EPVTC, e, payload);
  CHECK(u32(f, 84) == fourcc("DXT3"));
  CHECK(u32(f, 20) == 2 * 1 * 16);
  CHECK(f.size() == 128 + 2 * 1 * 2 * 16);
}

TEST_CASE("the DX10 option writes a 2D texture array of Z layers", "[dds]") {
  Extent3 e{9, 4, 5};
  for (auto [format, dxgi] : {std::pair{Format::PVTC, kDxgiBc1Unorm}, std::pair{Format::EPVTC, kDxgiBc2Unorm},
                              std::pair{Format::Raw, kDxgiR8Unorm}}) {
    std::vector<uint8_t> payload(*group_bytes(format, e), 0x5A);
    auto f = dds_file(format, e, payload, {.dx10 = true});
    REQUIRE(f.size() == 148 + payload.size());
    CHECK((u32(f, 8) & 0x800000) == 0);  // no DDSD_DEPTH
    CHECK(u32(f, 24) == 0);
    CHECK(u32(f, 84) == fourcc("DX10"));
    CHECK(u32(f, 112) == 0);  // not a volume
    CHECK(u32(f, 128) == dxgi);
    CHECK(u32(f, 132) == 3);  // DDS_DIMENSION_TEXTURE2D
    CHECK(u32(f, 136) == 0);
    CHECK(u32(f, 140) == 5);  // arraySize = Z
    CHECK(std::equal(payload.begin(), payload.end(), f.begin() + 148));
  }
}

TEST_CASE("raw groups export as an 8-bit luminance volume", "[dds]") {
  Extent3 e{7, 3, 2};
  std::vector<uint8_t> payload(e.voxels());
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i * 5 + 1);
  auto f = dds_file(Format::Raw, e, payload);
  CHECK((u32(f, 8) & 0x8) != 0);  // DDSD_PITCH
  CHECK(u32(f, 20) == 7);
  CHECK(u32(f, 80) == 0x20000);  // DDPF_LUMINANCE
  CHECK(u32(f, 88) == 8);
  CHECK(u32(f, 92) == 0xFF);

  test::TempDir dir;
  write_dds(dir / "raw.dds", Format::Raw, e, payload);
  OiioImage img = read_with_oiio(dir / "raw.dds");
  CHECK(img.width == 7);
  CHECK(img.height == 3);
  CHECK(img.depth == 2);
  CHECK(img.texture_format == "Volume Texture");
  REQUIRE(img.channels >= 1);
  bool same = true;
  for (uint64_t i = 0; i < uint64_t(e.x) * e.y; ++i) same = same && img.texels[i * img.channels] == payload[i];
  CHECK(same);
}

TEST_CASE("OpenImageIO reads an exported PVTC volume and decodes a constant block stream exactly", "[dds][oiio]") {
  test::TempDir dir;
  Extent3 e{6, 5, 3};
  // RGB565 (20, 40, 10) expands by bit replication to (165, 162, 82); c1 = 0 < c0 keeps 4-colour mode.
  const uint16_t c0 = uint16_t(20 << 11 | 40 << 5 | 10);
  auto payload = repeat(constant_bc1(c0), *group_bytes(Format::PVTC, e));
  write_dds(dir / "g.dds", Format::PVTC, e, payload);
  CHECK(test::read_bytes(dir / "g.dds") == dds_file(Format::PVTC, e, payload));
  OiioImage img = read_with_oiio(dir / "g.dds");
  CHECK(img.width == 6);
  CHECK(img.height == 5);
  CHECK(img.depth == 3);
  CHECK(img.compression == "DXT1");
  CHECK(img.texture_format == "Volume Texture");
  REQUIRE(img.channels >= 3);
  size_t wrong = 0;
  for (size_t t = 0; t < size_t(e.x) * e.y; ++t) {
    const uint8_t* px = &img.texels[t * img.channels];
    wrong += px[0] != 165 || px[1] != 162 || px[2] != 82 || (img.channels == 4 && px[3] != 255);
  }
  CHECK(wrong == 0);
}

TEST_CASE("OpenImageIO reads an exported E-PVTC volume: explicit alpha 17k and the colour", "[dds][oiio]") {
  test::TempDir dir;
  Extent3 e{8, 8, 2};
  const uint16_t c0 = uint16_t(31 << 11 | 0 << 5 | 16);  // (255, 0, 132)
  std::vector<uint8_t> block(8, 0x55);                   // every alpha nibble 5: 85
  auto colour = constant_bc1(c0);
  block.insert(block.end(), colour.begin(), colour.end());
  auto payload = repeat(block, *group_bytes(Format::EPVTC, e));
  write_dds(dir / "g.dds", Format::EPVTC, e, payload);
  OiioImage img = read_with_oiio(dir / "g.dds");
  CHECK(img.depth == 2);
  CHECK(img.compression == "DXT3");
  REQUIRE(img.channels == 4);
  size_t wrong = 0;
  for (size_t t = 0; t < size_t(e.x) * e.y; ++t) {
    const uint8_t* px = &img.texels[t * 4];
    wrong += px[0] != 255 || px[1] != 0 || px[2] != 132 || px[3] != 85;
  }
  CHECK(wrong == 0);
}

TEST_CASE("a PVTC group encoded from constant steps reaches OpenImageIO exactly", "[dds][oiio]") {
  // Steps of 165, 162 and 82 are exactly representable as the 5-, 6- and 5-bit endpoints 20, 40, 10, so
  // any encoder reproduces them and every decoder returns them unchanged.
  Extent3 e{10, 7, 2};
  std::vector<uint8_t> r(e.voxels(), 165), g(e.voxels(), 162), b(e.voxels(), 82);
  std::vector<std::span<const uint8_t>> steps = {r, g, b};
  EncodeOptions opt;
  opt.format = Format::PVTC;
  std::vector<uint8_t> payload = encode_group(opt, e, steps);
  test::TempDir dir;
  write_dds(dir / "c.dds", Format::PVTC, e, payload);
  OiioImage img = read_with_oiio(dir / "c.dds");
  CHECK(img.width == 10);
  CHECK(img.height == 7);
  CHECK(img.depth == 2);
  REQUIRE(img.channels >= 3);
  size_t wrong = 0;
  for (size_t t = 0; t < size_t(e.x) * e.y; ++t) {
    const uint8_t* px = &img.texels[t * img.channels];
    wrong += px[0] != 165 || px[1] != 162 || px[2] != 82;
  }
  CHECK(wrong == 0);
}
