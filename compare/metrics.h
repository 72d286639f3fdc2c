// Image comparison metrics (SPEC §9), in one unit for every sample type: 1/255 of full scale, i.e. an 8-bit
// LSB (exact for 8-bit images; 16-bit code values are scaled by 255/65535, float values by 255).
// With e = |a − b| per sample in that unit, over N pixels of C channels:
//   max error   the largest e, with its pixel, channel and both images' code values (first in scan order)
//   mean error  Σe / (N·C)
//   RMSE        sqrt(Σe² / (N·C))
//   PSNR        20·log10(255 / RMSE) dB (= 20·log10(1/RMSE) on a [0,1] scale, OIIO's definition); +inf when
//               the images are identical
//   SSIM        compare/ssim.h, mean over channels; NaN when the image is smaller than the 11×11 window
//   warn/fail   pixels with any channel's e strictly above the threshold, as a count and a percentage
// The same per channel. docs/compare.md holds the full definitions.
#pragma once

#include <cstdint>
#include <vector>

#include "compare/image.h"
#include "compare/thresholds.h"
#include "util/progress.h"

namespace pvtc::compare {

struct WorstSample {
  double error = 0;  // in LSB
  int x = 0, y = 0, channel = 0;
  double a = 0, b = 0;  // the code values of the two images there
};

struct ChannelMetrics {
  WorstSample max;  // channel is this channel
  double mean_error = 0;
  double rmse = 0;
  double psnr = 0;
  double ssim = 0;
};

struct ThresholdCount {
  double threshold = 0;
  uint64_t pixels = 0;
  double percent = 0;
};

struct Metrics {
  int width = 0, height = 0, channels = 0;
  uint64_t pixels = 0;
  WorstSample max;
  double mean_error = 0;
  double rmse = 0;
  double psnr = 0;
  double ssim = 0;
  std::vector<ChannelMetrics> channel;
  ThresholdCount warn, fail;
  Verdict verdict = Verdict::pass;
};

// The error of one sample pair in LSB: |a·s_a − b·s_b| with s = to_lsb(type); for equal types the
// difference of the code values is taken first, so integer images give exact integers.
inline double sample_error(float a, SampleType ta, float b, SampleType tb) {
  if (ta == tb) {
    double d = double(a) - double(b);
    return (d < 0 ? -d : d) * to_lsb(ta);
  }
  double d = double(a) * to_lsb(ta) - double(b) * to_lsb(tb);
  return d < 0 ? -d : d;
}

// Compares two images of the same size and channel count (check same_size() first: throws
// std::invalid_argument otherwise). Reports progress as "compare", one unit per pass (errors, then SSIM of
// each channel).
Metrics compare_images(const ConstImageView& a, const ConstImageView& b, const Thresholds& thresholds,
                       const Progress& progress = {});

}  // namespace pvtc::compare
