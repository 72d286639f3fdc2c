// The in-process PNG path (compare/png_io.h) against OpenImageIO's PNG plugin, the path it replaced: each
// reads what the other wrote with the same samples, for every channel count and both depths, and a float
// image goes to 8 bits with the same rounding.
#include "compare/png_io.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "compare/image_io.h"
#include "compare/image_module.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc::compare;
namespace fs = std::filesystem;

namespace {

Image random_image(int w, int h, int channels, SampleType type, uint32_t seed) {
  Image img(w, h, channels, type);
  std::mt19937 rng(seed);
  const double full = full_scale(type);
  for (float& v : img.samples())
    v = type == SampleType::f32 ? float(rng() % 1001) / 1000.0f : float(rng() % uint32_t(full + 1));
  // Alpha 0 under non-zero colour: a premultiplying path would lose the colour.
  if (channels == 2 || channels == 4) img.at(0, 0, channels - 1) = 0, img.at(0, 0, 0) = float(full);
  return img;
}

void require_same_samples(const Image& a, const Image& b) {
  REQUIRE(a.width() == b.width());
  REQUIRE(a.height() == b.height());
  REQUIRE(a.channels() == b.channels());
  REQUIRE(a.type() == b.type());
  REQUIRE(std::equal(a.samples().begin(), a.samples().end(), b.samples().begin()));
}

}  // namespace

TEST_CASE("libpng's files and OpenImageIO's agree sample for sample, both ways") {
  pvtc::test::TempDir dir;
  for (SampleType type : {SampleType::u8, SampleType::u16})
    for (int channels = 1; channels <= 4; ++channels) {
      INFO(sample_type_name(type) << ", " << channels << " channels");
      const Image img = random_image(37, 11, channels, type, uint32_t(channels * 7 + int(type)));
      const fs::path ours = dir.path() / "ours.png", theirs = dir.path() / "theirs.png";
      write_image(ours, img);               // libpng
      write_image_oiio(theirs, img, type);  // OpenImageIO's PNG plugin
      REQUIRE(is_png_file(ours));
      require_same_samples(read_image_oiio(ours), img);
      require_same_samples(read_png(theirs), img);
      require_same_samples(read_image(ours), img);
    }
}

TEST_CASE("a float image is stored in PNG as 8 bits, rounded as OpenImageIO rounds") {
  pvtc::test::TempDir dir;
  Image img(1001, 2, 1, SampleType::f32);  // every thousandth of full scale: exact halves among them (0.7·255)
  for (int x = 0; x <= 1000; ++x) img.at(x, 0, 0) = float(x) / 1000.0f, img.at(x, 1, 0) = float(x) / 1000.0f - 0.25f;
  write_image(dir.path() / "ours.png", img, SampleType::f32);
  write_image_oiio(dir.path() / "theirs.png", img, SampleType::f32);
  const Image ours = read_png(dir.path() / "ours.png");
  CHECK(ours.type() == SampleType::u8);
  require_same_samples(ours, read_png(dir.path() / "theirs.png"));
}

TEST_CASE("a PNG file is recognised by content, and a damaged one is a FileError naming it") {
  pvtc::test::TempDir dir;
  const fs::path good = dir.path() / "frame.png";
  write_image(good, random_image(8, 8, 4, SampleType::u8, 1));
  const fs::path renamed = dir.path() / "frame.bin";
  fs::copy_file(good, renamed);
  CHECK(is_png_file(renamed));
  CHECK_FALSE(has_png_extension(renamed));
  CHECK(has_png_extension(dir.path() / "A.PNG"));
  require_same_samples(read_image(renamed), read_image(good));

  const fs::path cut = dir.path() / "cut.png";
  {
    std::ifstream in(good, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  REQUIRE_THROWS_AS(read_image(cut), pvtc::FileError);
  try {
    read_image(cut);
  } catch (const pvtc::FileError& e) {
    CHECK(std::string(e.what()).find("cut.png: cannot read as PNG") != std::string::npos);
  }
}

TEST_CASE("a GL frame's RGBA8 bytes encode to the same PNG file as the image made of them") {
  pvtc::test::TempDir dir;
  for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {64, 48}}) {
    std::vector<uint8_t> rgba(size_t(w) * size_t(h) * 4);
    std::mt19937 rng(uint32_t(w * 31 + h));
    for (uint8_t& b : rgba) b = uint8_t(rng() % 4 == 0 ? 0 : rng());  // runs of zeros, as frames have
    const Image img = image_from_gl_rgba8(rgba, w, h);
    CHECK(encode_png_rgba8("f.png", rgba, w, h) == encode_png("f.png", img, SampleType::u8));
    write_gl_rgba8(dir.path() / "f.png", rgba, w, h);  // flipped: the file's top row is GL's last
    require_same_samples(read_image(dir.path() / "f.png"), img);
  }
  CHECK_THROWS_AS(encode_png_rgba8("f.png", std::vector<uint8_t>(15), 2, 2), std::invalid_argument);
}
