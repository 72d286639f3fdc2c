// The fixed text report of a comparison, in the manner of idiff: mean error, RMS, PSNR, SSIM, the max error
// with its pixel, channel and both values, per-channel maxima, the pixels over the warn and fail thresholds,
// the worst blocks, and one last word: PASS, WARNING or FAILURE.
#pragma once

#include <string>
#include <vector>

#include "compare/error_maps.h"
#include "compare/image.h"
#include "compare/metrics.h"

namespace pvtc::compare {

struct ImageInfo {
  std::string path;
  int width = 0, height = 0, channels = 0;
  SampleType type = SampleType::u8;
};
ImageInfo describe(std::string path, const ConstImageView& image);

struct ReportInput {
  ImageInfo a, b;
  Metrics metrics;
  int block = 4;
  std::vector<BlockRank> worst_blocks;
};

std::string text_report(const ReportInput& r);

// The same fields as JSON (`pvtc compare --json`, the Python module's compare()), in the report's order,
// two-space indent; +inf (PSNR of identical images, an unset hard limit) and NaN (SSIM of an image smaller
// than its window) become null.
std::string json_report(const ReportInput& r, const Thresholds& t);
// The JSON of two images that differ in size: both described, verdict FAILURE, size_mismatch true.
std::string size_mismatch_json(const ImageInfo& a, const ImageInfo& b);

// "%g"-style text of a number with `digits` significant digits; "inf" and "n/a" (NaN) spelled out.
std::string format_number(double v, int digits = 6);

}  // namespace pvtc::compare
