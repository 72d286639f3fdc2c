// SSIM: known values, and agreement with scikit-image's structural_similarity (the system python's
// python3-skimage) on pairs written to PNG here. A missing scikit-image is a failure, never a skip.
#include "compare/ssim.h"

#include <sys/wait.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "compare/image_io.h"
#include "compare/metrics.h"
#include "compare/synthetic_test.h"
#include "tests/support/temp_dir.h"

using namespace pvtc::compare;

#ifndef PVTC_COMPARE_SOURCE_DIR
#error "the build defines PVTC_COMPARE_SOURCE_DIR (compare/CMakeLists.txt)"
#endif

namespace {

struct SkimageResult {
  int status = -1;
  std::string output;
  std::map<int, double> channel;
  double mean = NAN;
};

SkimageResult skimage_ssim(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::string cmd =
      "/usr/bin/python3 '" PVTC_COMPARE_SOURCE_DIR "/ssim_skimage.py' '" + a.string() + "' '" + b.string() + "' 2>&1";
  SkimageResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buf;
  while (std::fgets(buf.data(), int(buf.size()), p)) r.output += buf.data();
  const int rc = ::pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::istringstream in(r.output);
  std::string word;
  while (in >> word) {
    if (word == "channel") {
      int c;
      double v;
      in >> c >> v;
      r.channel[c] = v;
    } else if (word == "mean") {
      in >> r.mean;
    }
  }
  return r;
}

// Writes the pair to PNG, reads it back through compare/ and checks every channel against scikit-image.
void check_against_skimage(const Image& a, const Image& b, const char* what) {
  INFO(what);
  pvtc::test::TempDir dir;
  write_image(dir / "a.png", a);
  write_image(dir / "b.png", b);
  const Image ra = read_image(dir / "a.png");
  const Image rb = read_image(dir / "b.png");
  const SkimageResult sk = skimage_ssim(dir / "a.png", dir / "b.png");
  INFO("python output:\n" << sk.output);
  if (sk.status == 3)
    FAIL("scikit-image is missing: install the Debian package python3-skimage (scripts/packages.txt)");
  REQUIRE(sk.status == 0);
  REQUIRE(int(sk.channel.size()) == a.channels());
  double mean = 0;
  for (int c = 0; c < a.channels(); ++c) {
    const double ours = ssim_channel(ra, rb, c);
    INFO("channel " << c << ": ours " << ours << ", scikit-image " << sk.channel.at(c));
    CHECK(std::abs(ours - sk.channel.at(c)) <= 1e-9);
    mean += ours;
  }
  mean /= a.channels();
  CHECK(std::abs(mean - sk.mean) <= 1e-9);
  CHECK(std::abs(compare_images(ra, rb, Thresholds{}).ssim - sk.mean) <= 1e-9);
}

}  // namespace

TEST_CASE("SSIM known values") {
  const Image a = test::noise(20, 16, 3, SampleType::u8, 11);
  for (int c = 0; c < 3; ++c) CHECK(ssim_channel(a, a, c) == Approx(1.0).margin(1e-12));

  // Constant images: no variance, so SSIM = (2·μa·μb + C1) / (μa² + μb² + C1) exactly.
  const double c1 = (0.01 * 255) * (0.01 * 255);
  const Image p = test::constant(15, 12, 1, SampleType::u8, 100);
  const Image q = test::constant(15, 12, 1, SampleType::u8, 120);
  CHECK(ssim_channel(p, q, 0) ==
        Approx((2 * 100.0 * 120.0 + c1) / (100.0 * 100.0 + 120.0 * 120.0 + c1)).epsilon(1e-12));

  // Symmetric in its arguments, below 1 for a real difference.
  const Image b = test::add_noise(a, 20, 12);
  CHECK(ssim_channel(a, b, 1) == Approx(ssim_channel(b, a, 1)).epsilon(1e-12));
  CHECK(ssim_channel(a, b, 1) < 0.99);
}

TEST_CASE("SSIM is undefined below the 11x11 window") {
  CHECK_FALSE(ssim_defined(10, 50));
  CHECK(ssim_defined(11, 11));
  CHECK(std::isnan(ssim_channel(Image(10, 20, 1, SampleType::u8), Image(10, 20, 1, SampleType::u8), 0)));
  CHECK(std::isnan(compare_images(Image(10, 20, 1, SampleType::u8), Image(10, 20, 1, SampleType::u8), {}).ssim));
}

// The definition written out directly: a 2D window per valid centre, no separable passes.
static double direct_ssim(const Image& a, const Image& b, int c) {
  double g[11], gs = 0;
  for (int k = 0; k < 11; ++k) gs += g[k] = std::exp(-0.5 * (k - 5) * (k - 5) / (1.5 * 1.5));
  const double c1 = 2.55 * 2.55, c2 = 7.65 * 7.65;
  double total = 0;
  int windows = 0;
  for (int y = 5; y + 5 < a.height(); ++y)
    for (int x = 5; x + 5 < a.width(); ++x) {
      double ma = 0, mb = 0, maa = 0, mbb = 0, mab = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          const double w = g[i] * g[j] / (gs * gs);
          const double va = a.at(x + i - 5, y + j - 5, c), vb = b.at(x + i - 5, y + j - 5, c);
          ma += w * va, mb += w * vb, maa += w * va * va, mbb += w * vb * vb, mab += w * va * vb;
        }
      total += (2 * ma * mb + c1) * (2 * (mab - ma * mb) + c2) /
               ((ma * ma + mb * mb + c1) * (maa - ma * ma + mbb - mb * mb + c2));
      ++windows;
    }
  return total / windows;
}

TEST_CASE("SSIM equals the direct definition over the valid windows") {
  const Image a = test::noise(11, 11, 1, SampleType::u8, 13);  // exactly one window
  const Image b = test::add_noise(a, 30, 14);
  CHECK(ssim_channel(a, b, 0) == Approx(direct_ssim(a, b, 0)).epsilon(1e-12));
  const Image p = test::noise(27, 19, 2, SampleType::u8, 15);
  const Image q = test::add_noise(p, 10, 16);
  for (int c = 0; c < 2; ++c) CHECK(ssim_channel(p, q, c) == Approx(direct_ssim(p, q, c)).epsilon(1e-12));
}

TEST_CASE("SSIM agrees with scikit-image on synthetic pairs", "[skimage]") {
  const Image n = test::noise(48, 40, 4, SampleType::u8, 21);
  check_against_skimage(n, test::add_noise(n, 8, 22), "RGBA noise vs noise + ±8");
  check_against_skimage(n, test::add_noise(n, 60, 23), "RGBA noise vs noise + ±60");
  check_against_skimage(test::gradient(37, 29, 3, 0.0), test::gradient(37, 29, 3, 1.5), "shifted RGB gradients");
  Image one = test::gradient(33, 21, 3, 0.0);
  Image other = one;
  other.at(16, 10, 1) = other.at(16, 10, 1) > 127 ? 0.0f : 255.0f;
  check_against_skimage(one, other, "a single differing pixel");
  check_against_skimage(test::noise(11, 11, 1, SampleType::u8, 24), test::noise(11, 11, 1, SampleType::u8, 25),
                        "grey 11x11, one window");
  check_against_skimage(test::constant(16, 16, 3, SampleType::u8, 0), test::constant(16, 16, 3, SampleType::u8, 255),
                        "black vs white");
}
