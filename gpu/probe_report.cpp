#include "gpu/probe_report.h"

#include <nlohmann/json.hpp>

namespace pvtc::gpu {
namespace {

nlohmann::json to_json(const ProbeResult& r) {
  nlohmann::json j{{"name", r.name},
                   {"summary", r.summary},
                   {"passed", r.passed},
                   {"notes", r.notes},
                   {"stage", std::string(reference::to_string(r.stage))},
                   {"matched", r.matched},
                   {"closest", r.closest},
                   {"closest_mismatches", r.closest_mismatches}};
  j["cases"] = nlohmann::json::array();
  for (const auto& c : r.cases)
    j["cases"].push_back({{"name", c.name},
                          {"model", c.model},
                          {"must_match", c.must_match()},
                          {"role", std::string(to_string(c.role))},
                          {"samples", c.samples},
                          {"mismatches", c.mismatches},
                          {"max_abs_diff", c.max_abs_diff},
                          {"worst", c.worst}});
  return j;
}

}  // namespace

std::string probe_report_json(const GlInfo& context, const std::vector<ProbeResult>& results) {
  nlohmann::json out{{"renderer", context.renderer},
                     {"version", context.version},
                     {"platform", context.platform},
                     {"probes", nlohmann::json::array()}};
  bool all_passed = true;
  for (const auto& r : results) {
    out["probes"].push_back(to_json(r));
    all_passed = all_passed && r.passed;
  }
  // Per stage the model that matched, then the row of the driver-model table they add up to.
  const DriverIdentification id = identify_driver(results);
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& st : id.stages)
    stages[std::string(reference::to_string(st.stage))] =
        st.matched.empty() ? nlohmann::json(nullptr) : nlohmann::json(st.matched.front());
  out["stages"] = stages;
  out["driver_model"] = id.model ? nlohmann::json(std::string(id.model->name)) : nlohmann::json(nullptr);
  out["closest_model"] = id.closest ? nlohmann::json(std::string(id.closest->name)) : nlohmann::json(nullptr);
  out["differing_stages"] = id.differing_stages;
  out["identification"] = id.summary();
  out["passed"] = all_passed;
  return out.dump(2);
}

}  // namespace pvtc::gpu
