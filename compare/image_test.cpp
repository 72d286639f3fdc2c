// The image model and its I/O: views, round trips through PNG 8/16-bit and EXR half/float that keep the
// stored values (no alpha premultiplication), clear FileErrors, and atomic writes.
#include "compare/image.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "compare/image_io.h"
#include "compare/synthetic_test.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc::compare;
namespace fs = std::filesystem;

namespace {

void require_equal(const Image& a, const Image& b) {
  REQUIRE(a.width() == b.width());
  REQUIRE(a.height() == b.height());
  REQUIRE(a.channels() == b.channels());
  REQUIRE(a.type() == b.type());
  for (size_t i = 0; i < a.samples().size(); ++i) {
    INFO("sample " << i);
    REQUIRE(a.samples()[i] == b.samples()[i]);
  }
}

size_t files_in(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("views address pixels and regions of an image") {
  Image img(5, 4, 3, SampleType::u8);
  img.at(3, 2, 1) = 42;
  ConstImageView v = img.view();
  CHECK(v.at(3, 2, 1) == 42);
  CHECK(v.row_stride == 15);
  ConstImageView r = v.region(2, 1, 2, 2);
  CHECK(r.width == 2);
  CHECK(r.at(1, 1, 1) == 42);
  CHECK(img.samples().size() == 60);
  CHECK_THROWS_AS(Image(2, 2, 5, SampleType::u8), std::invalid_argument);
  CHECK(channel_name(4, 3) == "A");
  CHECK(channel_name(1, 0) == "Y");
}

TEST_CASE("GL's bottom-up RGBA8 rows become an image with row 0 at the top") {
  // 3 x 3 pixels, each sample 16·(GL row) + 4·x + channel, so every value says where it came from
  const int w = 3, h = 3;
  std::vector<uint8_t> gl(size_t(w * h * 4));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) gl[size_t((y * w + x) * 4 + c)] = uint8_t(16 * y + 4 * x + c);
  const Image img = image_from_gl_rgba8(gl, w, h);
  CHECK(img.type() == SampleType::u8);
  CHECK(img.channels() == 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) CHECK(img.at(x, y, c) == float(16 * (h - 1 - y) + 4 * x + c));
  CHECK_THROWS_AS(image_from_gl_rgba8(std::span(gl).first(gl.size() - 1), w, h), std::invalid_argument);

  std::vector<uint8_t> flipped = gl;
  flip_rows(flipped, size_t(w) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) CHECK(flipped[size_t((y * w + x) * 4 + c)] == img.at(x, y, c));
  flip_rows(flipped, size_t(w) * 4);
  CHECK(flipped == gl);  // an involution; the middle row of an odd height stays
}

TEST_CASE("units: every sample type maps full scale to 255 LSB") {
  CHECK(to_lsb(SampleType::u8) == 1.0);
  CHECK(to_lsb(SampleType::u16) * 65535.0 == Approx(255.0).epsilon(1e-15));
  CHECK(to_lsb(SampleType::f32) == 255.0);
  CHECK(to_lsb(SampleType::f16) == 255.0);
}

TEST_CASE("PNG 8-bit RGBA round trip keeps stored values, alpha not premultiplied") {
  pvtc::test::TempDir dir;
  Image img = test::noise(23, 17, 4, SampleType::u8, 1);
  img.at(0, 0, 0) = 200, img.at(0, 0, 1) = 100, img.at(0, 0, 2) = 50, img.at(0, 0, 3) = 64;  // colour > alpha
  img.at(1, 0, 3) = 0;  // fully transparent, colour kept
  write_image(dir / "a.png", img);
  require_equal(read_image(dir / "a.png"), img);
}

TEST_CASE("PNG 16-bit and grey round trips") {
  pvtc::test::TempDir dir;
  Image img = test::noise(9, 11, 3, SampleType::u16, 2);
  write_image(dir / "a.png", img);
  require_equal(read_image(dir / "a.png"), img);
  Image grey = test::noise(8, 3, 1, SampleType::u8, 3);
  write_image(dir / "g.png", grey);
  require_equal(read_image(dir / "g.png"), grey);
}

TEST_CASE("EXR half and float round trips") {
  pvtc::test::TempDir dir;
  Image half(6, 5, 4, SampleType::f16);
  Image full(6, 5, 4, SampleType::f32);
  int i = 0;
  for (float& v : half.samples()) v = float(i++ % 256) / 256.0f;  // exact in half
  i = 0;
  for (float& v : full.samples()) v = float(i++) * 0.0123456789f - 0.5f;  // negative and > 1 kept
  write_image(dir / "h.exr", half);
  write_image(dir / "f.exr", full);
  require_equal(read_image(dir / "h.exr"), half);
  require_equal(read_image(dir / "f.exr"), full);
}

TEST_CASE("writing converts code values to the file's sample type") {
  pvtc::test::TempDir dir;
  Image img(2, 1, 1, SampleType::u16);
  img.at(0, 0, 0) = 257 * 7;  // exactly 7 in 8 bits
  img.at(1, 0, 0) = 65535;
  write_image(dir / "a.png", img, SampleType::u8);
  Image back = read_image(dir / "a.png");
  CHECK(back.type() == SampleType::u8);
  CHECK(back.at(0, 0, 0) == 7);
  CHECK(back.at(1, 0, 0) == 255);
}

TEST_CASE("unreadable inputs give a FileError naming the file") {
  pvtc::test::TempDir dir;
  const fs::path missing = dir / "missing.png";
  try {
    read_image(missing);
    FAIL("no error");
  } catch (const pvtc::FileError& e) {
    CHECK(e.file() == missing);
    CHECK(std::string(e.what()).find("no such file") != std::string::npos);
  }
  pvtc::test::write_bytes(dir / "junk.png", {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'});
  CHECK_THROWS_AS(read_image(dir / "junk.png"), pvtc::FileError);
  CHECK_THROWS_AS(read_image(dir.path()), pvtc::FileError);
  // A PNG cut short.
  write_image(dir / "whole.png", test::noise(64, 64, 3, SampleType::u8, 4));
  auto bytes = pvtc::test::read_bytes(dir / "whole.png");
  bytes.resize(bytes.size() / 2);
  pvtc::test::write_bytes(dir / "cut.png", bytes);
  CHECK_THROWS_AS(read_image(dir / "cut.png"), pvtc::FileError);
}

TEST_CASE("a failed write leaves no file and no temporary behind, and keeps an earlier file") {
  pvtc::test::TempDir dir;
  const Image img = test::noise(4, 4, 3, SampleType::u8, 5);
  CHECK_THROWS_AS(write_image(dir / "no_such_dir" / "a.png", img), pvtc::FileError);

  pvtc::test::write_bytes(dir / "out.unknownformat", {1, 2, 3});
  CHECK_THROWS_AS(write_image(dir / "out.unknownformat", img), pvtc::FileError);
  CHECK(pvtc::test::read_bytes(dir / "out.unknownformat") == std::vector<uint8_t>{1, 2, 3});
  CHECK(files_in(dir.path()) == 1);

  // A successful write replaces the earlier file whole.
  pvtc::test::write_bytes(dir / "b.png", {9, 9});
  write_image(dir / "b.png", img);
  require_equal(read_image(dir / "b.png"), img);
  CHECK(files_in(dir.path()) == 2);
}
