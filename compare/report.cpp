#include "compare/report.h"

#include <cmath>
#include <cstdio>

#include "compare/ssim.h"

namespace pvtc::compare {

namespace {

void line(std::string& out, const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  out += buf;
  out += '\n';
}

std::string info_line(const ImageInfo& i) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s: %d x %d, %d channel%s, %s", i.path.c_str(), i.width, i.height, i.channels,
                i.channels == 1 ? "" : "s", sample_type_name(i.type).data());
  return buf;
}

// A code value as the file holds it: integers for 8/16-bit images, %g for float ones.
std::string code_value(double v, SampleType t) {
  return (t == SampleType::u8 || t == SampleType::u16) ? format_number(v, 10) : format_number(v, 8);
}

}  // namespace

ImageInfo describe(std::string path, const ConstImageView& image) {
  return {std::move(path), image.width, image.height, image.channels, image.type};
}

std::string format_number(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string text_report(const ReportInput& r) {
  const Metrics& m = r.metrics;
  std::string out;
  line(out, "Comparing \"%s\" and \"%s\"", r.a.path.c_str(), r.b.path.c_str());
  line(out, "  A %s", info_line(r.a).c_str());
  line(out, "  B %s", info_line(r.b).c_str());
  line(out, "  Errors in 1/255 of full scale (8-bit LSB)");
  line(out, "  Mean error = %s", format_number(m.mean_error).c_str());
  line(out, "  RMS error = %s", format_number(m.rmse).c_str());
  line(out, "  Peak SNR = %s dB", format_number(m.psnr).c_str());
  if (std::isnan(m.ssim))
    line(out, "  SSIM = n/a (smaller than the %dx%d window)", 2 * kSsimRadius + 1, 2 * kSsimRadius + 1);
  else
    line(out, "  SSIM = %s", format_number(m.ssim, 8).c_str());
  line(out, "  Max error  = %s @ (%d, %d, %s)  values are %s vs %s", format_number(m.max.error).c_str(), m.max.x,
       m.max.y, channel_name(m.channels, m.max.channel).data(), code_value(m.max.a, r.a.type).c_str(),
       code_value(m.max.b, r.b.type).c_str());
  for (const ChannelMetrics& c : m.channel)
    line(out, "    %s: max %s @ (%d, %d)  values %s vs %s, mean %s, RMS %s, PSNR %s dB, SSIM %s",
         channel_name(m.channels, c.max.channel).data(), format_number(c.max.error).c_str(), c.max.x, c.max.y,
         code_value(c.max.a, r.a.type).c_str(), code_value(c.max.b, r.b.type).c_str(),
         format_number(c.mean_error).c_str(), format_number(c.rmse).c_str(), format_number(c.psnr).c_str(),
         format_number(c.ssim, 8).c_str());
  line(out, "  %llu pixels (%s%%) over %s (warn)", (unsigned long long)m.warn.pixels,
       format_number(m.warn.percent, 3).c_str(), format_number(m.warn.threshold).c_str());
  line(out, "  %llu pixels (%s%%) over %s (fail)", (unsigned long long)m.fail.pixels,
       format_number(m.fail.percent, 3).c_str(), format_number(m.fail.threshold).c_str());
  if (!r.worst_blocks.empty()) {
    line(out, "  Worst %dx%d blocks (first pixel: max, RMS):", r.block, r.block);
    for (const BlockRank& b : r.worst_blocks)
      line(out, "    (%d, %d): %s, %s", b.bx * r.block, b.by * r.block, format_number(b.max).c_str(),
           format_number(b.rmse).c_str());
  }
  out += verdict_name(m.verdict);
  out += '\n';
  return out;
}

}  // namespace pvtc::compare
