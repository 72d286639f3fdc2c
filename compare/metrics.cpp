#include "compare/metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "compare/ssim.h"

namespace pvtc::compare {

namespace {

double psnr_of(double rmse) {
  return rmse == 0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / rmse);
}

}  // namespace

Metrics compare_images(const ConstImageView& a, const ConstImageView& b, const Thresholds& t,
                       const Progress& progress) {
  if (!a.same_size(b)) throw std::invalid_argument("compare_images: the images differ in size or channel count");
  Metrics m;
  m.width = a.width, m.height = a.height, m.channels = a.channels;
  m.pixels = uint64_t(a.width) * uint64_t(a.height);
  m.channel.resize(size_t(a.channels));
  m.warn.threshold = t.warn;
  m.fail.threshold = t.fail;

  std::vector<double> sum(size_t(a.channels), 0.0), sum_sq(size_t(a.channels), 0.0);
  // Until a larger error turns up, the worst sample is the first one (so an exact match reports (0, 0)).
  if (m.pixels > 0) {
    for (int c = 0; c < a.channels; ++c) m.channel[size_t(c)].max = {0, 0, 0, c, a.at(0, 0, c), b.at(0, 0, c)};
    m.max = m.channel[0].max;
  }
  for (int y = 0; y < a.height; ++y) {
    const float* pa = a.pixel(0, y);
    const float* pb = b.pixel(0, y);
    for (int x = 0; x < a.width; ++x) {
      bool over_warn = false, over_fail = false;
      for (int c = 0; c < a.channels; ++c, ++pa, ++pb) {
        const double e = sample_error(*pa, a.type, *pb, b.type);
        sum[size_t(c)] += e;
        sum_sq[size_t(c)] += e * e;
        WorstSample& w = m.channel[size_t(c)].max;
        if (e > w.error) w = {e, x, y, c, *pa, *pb};
        if (e > m.max.error) m.max = w;
        over_warn |= e > t.warn;
        over_fail |= e > t.fail;
      }
      m.warn.pixels += over_warn;
      m.fail.pixels += over_fail;
    }
  }

  const uint64_t passes = 1 + uint64_t(a.channels);
  report(progress, "compare", 1, passes);
  const double n = double(m.pixels);
  double total = 0, total_sq = 0, ssim_sum = 0;
  for (int c = 0; c < a.channels; ++c) {
    ChannelMetrics& cm = m.channel[size_t(c)];
    cm.mean_error = n > 0 ? sum[size_t(c)] / n : 0;
    cm.rmse = n > 0 ? std::sqrt(sum_sq[size_t(c)] / n) : 0;
    cm.psnr = psnr_of(cm.rmse);
    cm.ssim = ssim_channel(a, b, c);
    report(progress, "compare", 2 + uint64_t(c), passes);
    total += sum[size_t(c)];
    total_sq += sum_sq[size_t(c)];
    ssim_sum += cm.ssim;
  }
  const double samples = n * double(a.channels);
  m.mean_error = samples > 0 ? total / samples : 0;
  m.rmse = samples > 0 ? std::sqrt(total_sq / samples) : 0;
  m.psnr = psnr_of(m.rmse);
  m.ssim = ssim_sum / double(a.channels);  // NaN stays NaN when the window does not fit
  m.warn.percent = n > 0 ? 100.0 * double(m.warn.pixels) / n : 0;
  m.fail.percent = n > 0 ? 100.0 * double(m.fail.pixels) / n : 0;
  m.verdict = judge(t, m.pixels, m.warn.pixels, m.fail.pixels, m.max.error);
  return m;
}

}  // namespace pvtc::compare
