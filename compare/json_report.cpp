// compare/report.h's JSON report, ordered as the text report.
#include <nlohmann/json.hpp>

#include "compare/report.h"

namespace pvtc::compare {
namespace {

using json = nlohmann::ordered_json;  // keeps the report order

json image_json(const ImageInfo& i) {
  return {{"path", i.path},
          {"width", i.width},
          {"height", i.height},
          {"channels", i.channels},
          {"type", sample_type_name(i.type)}};
}

json worst_json(const WorstSample& w, int channels) {
  return {{"value", w.error}, {"x", w.x}, {"y", w.y}, {"channel", channel_name(channels, w.channel)},
          {"a", w.a},         {"b", w.b}};
}

}  // namespace

std::string json_report(const ReportInput& r, const Thresholds& t) {
  const Metrics& m = r.metrics;
  json channels = json::array();
  for (const ChannelMetrics& c : m.channel)
    channels.push_back({{"name", channel_name(m.channels, c.max.channel)},
                        {"max_error", worst_json(c.max, m.channels)},
                        {"mean_error", c.mean_error},
                        {"rms_error", c.rmse},
                        {"psnr", c.psnr},
                        {"ssim", c.ssim}});
  json blocks = json::array();
  for (const BlockRank& b : r.worst_blocks)
    blocks.push_back({{"x", b.bx * r.block}, {"y", b.by * r.block}, {"max", b.max}, {"rms", b.rmse}});
  auto count = [](const ThresholdCount& c) {
    return json{{"threshold", c.threshold}, {"pixels", c.pixels}, {"percent", c.percent}};
  };
  const json j = {{"a", image_json(r.a)},
                  {"b", image_json(r.b)},
                  {"unit", "1/255 of full scale"},
                  {"mean_error", m.mean_error},
                  {"rms_error", m.rmse},
                  {"psnr", m.psnr},
                  {"ssim", m.ssim},
                  {"max_error", worst_json(m.max, m.channels)},
                  {"channels", channels},
                  {"warn", count(m.warn)},
                  {"fail", count(m.fail)},
                  {"thresholds",
                   {{"fail", t.fail},
                    {"failpercent", t.fail_percent},
                    {"hardfail", t.hard_fail},
                    {"warn", t.warn},
                    {"warnpercent", t.warn_percent},
                    {"hardwarn", t.hard_warn}}},
                  {"block", r.block},
                  {"worst_blocks", blocks},
                  {"verdict", verdict_name(m.verdict)}};
  return j.dump(2);
}

std::string size_mismatch_json(const ImageInfo& a, const ImageInfo& b) {
  const json j = {{"a", image_json(a)}, {"b", image_json(b)}, {"verdict", "FAILURE"}, {"size_mismatch", true}};
  return j.dump(2);
}

}  // namespace pvtc::compare
