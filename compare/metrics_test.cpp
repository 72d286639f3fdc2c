// Known values of the metrics and the idiff-style verdict, thresholds at their edges.
#include "compare/metrics.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "compare/synthetic_test.h"

using namespace pvtc::compare;

TEST_CASE("identical images: no error, PSNR inf, SSIM 1, PASS") {
  const Image a = test::noise(32, 24, 4, SampleType::u8, 7);
  const Metrics m = compare_images(a, a, Thresholds{});
  CHECK(m.max.error == 0);
  CHECK(m.max.x == 0);
  CHECK(m.max.y == 0);
  CHECK(m.mean_error == 0);
  CHECK(m.rmse == 0);
  CHECK(std::isinf(m.psnr));
  CHECK(m.ssim == Approx(1.0).margin(1e-12));
  CHECK(m.warn.pixels == 0);
  CHECK(m.fail.pixels == 0);
  CHECK(m.verdict == Verdict::pass);
  for (const ChannelMetrics& c : m.channel) CHECK(std::isinf(c.psnr));
}

TEST_CASE("a single differing sample: max, location, values, counts, RMSE and PSNR") {
  Image a = test::constant(10, 10, 3, SampleType::u8, 100);
  Image b = a;
  b.at(3, 4, 2) = 110;  // 10 LSB in B at (3, 4)
  const Metrics m = compare_images(a, b, Thresholds{});
  CHECK(m.max.error == 10);
  CHECK(m.max.x == 3);
  CHECK(m.max.y == 4);
  CHECK(m.max.channel == 2);
  CHECK(m.max.a == 100);
  CHECK(m.max.b == 110);
  CHECK(m.pixels == 100);
  CHECK(m.fail.pixels == 1);
  CHECK(m.fail.percent == Approx(1.0));
  CHECK(m.mean_error == Approx(10.0 / 300.0));
  CHECK(m.rmse == Approx(std::sqrt(100.0 / 300.0)));
  CHECK(m.psnr == Approx(20 * std::log10(255.0 / std::sqrt(100.0 / 300.0))));
  CHECK(m.channel[2].max.error == 10);
  CHECK(m.channel[2].rmse == Approx(1.0));  // sqrt(100 / 100)
  CHECK(m.channel[2].psnr == Approx(20 * std::log10(255.0)));
  CHECK(m.channel[0].max.error == 0);
  CHECK(m.verdict == Verdict::failure);
}

TEST_CASE("the first of equal maxima in scan order is reported") {
  Image a = test::constant(4, 4, 2, SampleType::u8, 0);
  Image b = a;
  b.at(2, 1, 1) = 5;
  b.at(1, 3, 0) = 5;
  b.at(3, 0, 1) = 4;
  const Metrics m = compare_images(a, b, Thresholds{});
  CHECK(m.max.x == 2);
  CHECK(m.max.y == 1);
  CHECK(m.max.channel == 1);
}

TEST_CASE("thresholds at their edges") {
  Image a = test::constant(10, 10, 1, SampleType::u8, 50);
  Image b = a;
  b.at(0, 0, 0) = 53;  // one pixel 3 LSB off: 1 % of the pixels
  Thresholds t;
  auto verdict = [&](const Thresholds& t) { return compare_images(a, b, t).verdict; };

  t.fail = 3, t.warn = 3;  // equal to the error: not over
  CHECK(compare_images(a, b, t).fail.pixels == 0);
  CHECK(verdict(t) == Verdict::pass);
  t.fail = 2.999;
  CHECK(compare_images(a, b, t).fail.pixels == 1);
  CHECK(verdict(t) == Verdict::failure);

  t = Thresholds{};
  t.fail_percent = 1.0;  // 1 of 100 failing is allowed, not more
  t.warn = 3;
  CHECK(verdict(t) == Verdict::pass);
  t.fail_percent = 0.99;
  CHECK(verdict(t) == Verdict::failure);

  t = Thresholds{};
  t.fail = 10, t.warn = 10;
  t.hard_fail = 3;
  CHECK(verdict(t) == Verdict::pass);
  t.hard_fail = 2.5;
  CHECK(verdict(t) == Verdict::failure);
  t.hard_fail = 3;
  t.hard_warn = 2.5;
  CHECK(verdict(t) == Verdict::warning);
}

TEST_CASE("a difference over warn but within fail is a WARNING") {
  Image a = test::constant(8, 8, 4, SampleType::u8, 10);
  Image b = a;
  b.at(5, 5, 3) = 12;
  Thresholds t;
  t.fail = 4, t.warn = 1;
  const Metrics m = compare_images(a, b, t);
  CHECK(m.warn.pixels == 1);
  CHECK(m.fail.pixels == 0);
  CHECK(m.verdict == Verdict::warning);
  t.warn_percent = 100.0 / 64.0;
  CHECK(compare_images(a, b, t).verdict == Verdict::pass);
}

TEST_CASE("judge follows idiff's documented rule") {
  Thresholds t;
  t.fail_percent = 10, t.warn_percent = 20, t.hard_fail = 9, t.hard_warn = 5;
  CHECK(judge(t, 100, 0, 0, 0) == Verdict::pass);
  CHECK(judge(t, 100, 20, 10, 5) == Verdict::pass);
  CHECK(judge(t, 100, 21, 10, 5) == Verdict::warning);
  CHECK(judge(t, 100, 0, 0, 5.5) == Verdict::warning);
  CHECK(judge(t, 100, 0, 11, 0) == Verdict::failure);
  CHECK(judge(t, 100, 0, 0, 9.5) == Verdict::failure);
  CHECK(verdict_name(Verdict::warning) == "WARNING");
}

TEST_CASE("16-bit and float images are measured in 8-bit LSB") {
  Image a = test::constant(4, 4, 1, SampleType::u16, 0);
  Image b = a;
  b.at(1, 1, 0) = 257;  // 1/255 of full scale
  Metrics m = compare_images(a, b, Thresholds{});
  CHECK(m.max.error == Approx(1.0).epsilon(1e-12));
  CHECK(m.max.b == 257);

  // An 8-bit and a 16-bit image of the same intensities agree.
  Image c8 = test::constant(4, 4, 1, SampleType::u8, 7);
  Image c16 = test::constant(4, 4, 1, SampleType::u16, 7 * 257);
  m = compare_images(c8, c16, Thresholds{});
  CHECK(m.max.error == Approx(0).margin(1e-12));

  Image f = test::constant(4, 4, 1, SampleType::f32, 0.5f);
  Image g = f;
  g.at(0, 0, 0) = 0.5f + 2.0f / 255.0f;
  m = compare_images(f, g, Thresholds{});
  CHECK(m.max.error == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("compare_images refuses images of different sizes") {
  CHECK_THROWS_AS(compare_images(Image(4, 4, 3, SampleType::u8), Image(4, 5, 3, SampleType::u8), Thresholds{}),
                  std::invalid_argument);
  CHECK_THROWS_AS(compare_images(Image(4, 4, 3, SampleType::u8), Image(4, 4, 4, SampleType::u8), Thresholds{}),
                  std::invalid_argument);
}
