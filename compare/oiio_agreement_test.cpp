// Agreement with OpenImageIO's own comparison, OIIO::ImageBufAlgo::compare, on the same synthetic pairs.
// OIIO works on a [0,1] scale in float: its max error, RMS and mean error are ours divided by 255, its PSNR
// is ours, and its warn/fail counts match ours for thresholds divided by 255 (away from exact edges, where
// its float arithmetic may round either way).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "compare/metrics.h"
#include "compare/synthetic_test.h"

using namespace pvtc::compare;

namespace {

OIIO::ImageBuf to_imagebuf(const Image& img) {
  const bool wide = img.type() == SampleType::u16;
  OIIO::ImageSpec spec(img.width(), img.height(), img.channels(),
                       wide ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec);
  std::vector<uint16_t> v16(img.samples().begin(), img.samples().end());
  std::vector<uint8_t> v8(img.samples().begin(), img.samples().end());
  if (wide)
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT16, v16.data());
  else
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, v8.data());
  return buf;
}

void check_against_oiio(const Image& a, const Image& b, double warn, double fail, const char* what) {
  INFO(what);
  Thresholds t;
  t.warn = warn, t.fail = fail;
  const Metrics m = compare_images(a, b, t);
  const auto r = OIIO::ImageBufAlgo::compare(to_imagebuf(a), to_imagebuf(b), float(fail / 255.0), float(warn / 255.0));
  // (CompareResults::error is not read: OIIO 2.4 leaves it unset on success; the values below are checked.)
  INFO("ours: max " << m.max.error << " rms " << m.rmse << " psnr " << m.psnr << "; OIIO (x255): max "
                    << r.maxerror * 255 << " rms " << r.rms_error * 255 << " psnr " << r.PSNR);
  CHECK(m.max.error == Approx(r.maxerror * 255.0).epsilon(1e-5));
  CHECK(m.rmse == Approx(r.rms_error * 255.0).epsilon(1e-5));
  CHECK(m.mean_error == Approx(r.meanerror * 255.0).epsilon(1e-5));
  if (std::isinf(m.psnr))
    CHECK(std::isinf(r.PSNR));
  else
    CHECK(m.psnr == Approx(r.PSNR).margin(1e-4));
  CHECK(m.warn.pixels == r.nwarn);
  CHECK(m.fail.pixels == r.nfail);
}

}  // namespace

TEST_CASE("metrics agree with ImageBufAlgo::compare") {
  const Image n = test::noise(64, 48, 4, SampleType::u8, 31);
  check_against_oiio(n, test::add_noise(n, 8, 32), 2.5, 6.5, "RGBA noise vs noise + ±8");
  check_against_oiio(n, n, 0.5, 0.5, "identical");
  check_against_oiio(test::gradient(50, 30, 3, 0.0), test::gradient(50, 30, 3, 2.0), 3.5, 5.5, "shifted gradients");

  Image one = test::gradient(40, 40, 3, 0.0);
  Image other = one;
  other.at(17, 23, 1) += 9;
  check_against_oiio(one, other, 0.5, 4.5, "a single differing pixel");
  // With one differing sample the location is unique, and OIIO names the same one.
  const auto r = OIIO::ImageBufAlgo::compare(to_imagebuf(one), to_imagebuf(other), 1e-6f, 1e-6f);
  const Metrics m = compare_images(one, other, Thresholds{});
  CHECK(r.maxx == m.max.x);
  CHECK(r.maxy == m.max.y);
  CHECK(r.maxc == m.max.channel);

  const Image w = test::noise(32, 32, 3, SampleType::u16, 33);
  Image w2 = w;
  int i = 0;
  for (float& v : w2.samples()) v = float(std::clamp(int(v) + (i++ % 7) * 300 - 900, 0, 65535));
  check_against_oiio(w, w2, 1.5, 3.1, "16-bit noise vs offsets up to ±900/65535");
}
