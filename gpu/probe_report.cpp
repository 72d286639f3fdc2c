#include "gpu/probe_report.h"

#include <nlohmann/json.hpp>

namespace pvtc::gpu {
namespace {

nlohmann::json to_json(const ProbeResult& r) {
  nlohmann::json j{{"name", r.name}, {"summary", r.summary}, {"passed", r.passed}, {"notes", r.notes}};
  j["cases"] = nlohmann::json::array();
  for (const auto& c : r.cases)
    j["cases"].push_back({{"name", c.name},
                          {"must_match", c.must_match},
                          {"samples", c.samples},
                          {"mismatches", c.mismatches},
                          {"max_abs_diff", c.max_abs_diff},
                          {"worst", c.worst}});
  return j;
}

}  // namespace

std::string probe_report_json(const GlInfo& context, const std::vector<ProbeResult>& results) {
  nlohmann::json out{{"renderer", context.renderer}, {"version", context.version},
                     {"platform", context.platform}, {"probes", nlohmann::json::array()}};
  bool all_passed = true;
  for (const auto& r : results) {
    out["probes"].push_back(to_json(r));
    all_passed = all_passed && r.passed;
  }
  out["passed"] = all_passed;
  return out.dump(2);
}

}  // namespace pvtc::gpu
