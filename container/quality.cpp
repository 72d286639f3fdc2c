#include "container/quality.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace pvtc {
namespace {

// JSON has no infinity: identical data report a PSNR of null.
nlohmann::json psnr_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"max_abs", s.max_abs}, {"rmse", s.rmse()}, {"psnr", psnr_json(s.psnr())}, {"voxels", s.count}};
}

}  // namespace

ContainerQuality measure_quality(const ContainerReader& r, const StepSource& orig, const DecodeOptions& opt,
                                 const Progress& progress) {
  const ContainerHeader& h = r.header();
  if (orig.extent != h.extent || orig.steps != h.steps)
    throw UsageError(r.path().string() + " holds " + h.extent.to_string() + " x " + std::to_string(h.steps) +
                     " steps, the original " + orig.extent.to_string() + " x " + std::to_string(orig.steps) + " steps");
  ContainerQuality q;
  q.decode = opt;
  q.steps_per_group = format_info(h.format).steps_per_group;
  // One read buffer and one set of decoded steps for every group.
  GroupBuffers buffers;
  std::vector<std::vector<uint8_t>> steps(q.steps_per_group, std::vector<uint8_t>(h.extent.voxels()));
  const std::vector<std::span<uint8_t>> out(steps.begin(), steps.end());
  for (uint32_t g = 0; g < r.group_count(); ++g) {
    try {
      decode_group_into(h.format, h.extent, r.read_group_into(g, buffers), opt, out);
    } catch (const std::invalid_argument& e) {
      throw FileError(r.path(), "group " + std::to_string(g) + ": " + e.what());
    }
    for (uint32_t c = 0; c < q.steps_per_group; ++c) {
      const uint32_t t = g * q.steps_per_group + c;
      if (t >= h.steps) break;  // padding channels repeat the last step
      q.stats.steps.push_back(compare_voxels(orig.read(t), steps[c]));
      q.stats.overall += q.stats.steps.back();
      q.channel[c] += q.stats.steps.back();
    }
    report(progress, "comparing", g + 1, r.group_count());
  }
  return q;
}

ContainerQuality measure_quality(const ContainerReader& r, const Animation& orig, const DecodeOptions& opt,
                                 const Progress& progress) {
  const StepSource steps{orig.extent, orig.spacing, orig.range, orig.step_count(),
                         [&](uint32_t t) { return orig.steps.at(t); }};
  return measure_quality(r, steps, opt, progress);
}

std::string quality_json(const ContainerHeader& h, const ContainerQuality& q, const std::string& file,
                         const std::string& original) {
  const char* names[4] = {"R", "G", "B", "A"};
  const uint32_t n = q.steps_per_group;
  nlohmann::json j;
  j["file"] = file;
  j["original"] = original;
  j["format"] = to_string(h.format);
  j["profile"] = to_string(q.decode.profile);
  if (h.format == Format::EPVTC)
    j["ccc"] = q.decode.apply_ccc ? std::string(to_string(q.decode.ccc)) : std::string("none");
  j["overall"] = stats_json(q.stats.overall);
  j["steps"] = nlohmann::json::array();
  for (uint32_t t = 0; t < q.stats.steps.size(); ++t) {
    auto s = stats_json(q.stats.steps[t]);
    s["step"] = t;
    if (n >= 3) s["channel"] = names[t % n];
    j["steps"].push_back(s);
  }
  if (n >= 3)
    for (uint32_t c = 0; c < n; ++c) j["channels"][names[c]] = stats_json(q.channel[c]);
  j["flicker"] = {{"psnr_spread_db", q.stats.psnr_spread()},
                  {"psnr_stddev_db", q.stats.psnr_stddev()},
                  {"psnr_jitter_db", q.stats.psnr_jitter()}};
  return j.dump(2);
}

}  // namespace pvtc
