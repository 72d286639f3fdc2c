#include "gpu/probe.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace pvtc::gpu {

const ProbeCase* ProbeResult::find(std::string_view case_name) const {
  for (const auto& c : cases)
    if (c.name == case_name) return &c;
  return nullptr;
}

CaseRecorder::CaseRecorder(std::string name, std::string model, int channels) : channels_(channels) {
  c_.name = std::move(name);
  c_.role = model.empty() ? CaseRole::Info : model == kBoundsModel ? CaseRole::Bound : CaseRole::Model;
  c_.model = std::move(model);
}

std::string_view to_string(CaseRole r) {
  switch (r) {
    case CaseRole::Model:
      return "model";
    case CaseRole::Bound:
      return "bound";
    case CaseRole::Info:
      break;
  }
  return "info";
}

bool ProbeResult::model_matches(std::string_view model) const {
  bool any = false;
  for (const auto& c : cases)
    if (c.role == CaseRole::Model && c.model == model) {
      if (!c.exact()) return false;
      any = true;
    }
  return any;
}

bool ProbeResult::bounds_match() const {
  bool any = false;
  for (const auto& c : cases)
    if (c.role == CaseRole::Bound) {
      if (!c.exact()) return false;
      any = true;
    }
  return any;
}

void CaseRecorder::add(const reference::Texel& driver, const reference::Texel& model,
                       const std::function<std::string()>& describe) {
  ++c_.samples;
  int diff = 0;
  for (int ch = 0; ch < channels_; ++ch) diff = std::max(diff, std::abs(int(driver[ch]) - int(model[ch])));
  if (diff == 0) return;
  ++c_.mismatches;
  if (diff > c_.max_abs_diff || c_.worst.empty()) {
    c_.max_abs_diff = std::max(diff, c_.max_abs_diff);
    c_.worst = describe() + ": driver " + to_string(driver) + ", model " + to_string(model);
  }
}

ProbeResult new_result(std::string name, std::string summary, reference::Stage stage) {
  ProbeResult r;
  r.name = std::move(name);
  r.summary = std::move(summary);
  r.stage = stage;
  return r;
}

std::string to_string(const reference::Texel& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "(%d, %d, %d, %d)", t[0], t[1], t[2], t[3]);
  return buf;
}

void settle(ProbeResult& r, const std::vector<std::string>& candidates) {
  r.matched.clear();
  r.closest.clear();
  r.closest_mismatches = UINT64_MAX;
  for (const auto& m : candidates) {
    uint64_t mismatches = 0;
    bool any = false;
    for (const auto& c : r.cases)
      if (c.role == CaseRole::Model && c.model == m) {
        mismatches += c.mismatches;
        any = true;
      }
    if (!any) continue;
    if (mismatches == 0) r.matched.push_back(m);
    if (mismatches < r.closest_mismatches) {
      r.closest = m;
      r.closest_mismatches = mismatches;
    }
  }
  if (r.closest_mismatches == UINT64_MAX) r.closest_mismatches = 0;
  r.passed = !r.matched.empty();
  if (r.passed) {
    std::string names;
    for (const auto& m : r.matched) names += (names.empty() ? "" : ", ") + m;
    r.notes.push_back(std::string(reference::to_string(r.stage)) + " model matched bit for bit: " + names);
  } else if (!r.closest.empty()) {
    r.notes.push_back("no " + std::string(reference::to_string(r.stage)) + " model matches; closest: " + r.closest +
                      " (" + std::to_string(r.closest_mismatches) + " mismatching samples)");
  }
}

const reference::DriverModel& default_model(MesaDriver driver) {
  return reference::driver_model(driver == MesaDriver::Softpipe ? "softpipe" : "llvmpipe");
}

std::string stage_model(const reference::DriverModel& m, reference::Stage stage) {
  using reference::Stage;
  switch (stage) {
    case Stage::Decode:
      return std::string(pvtc::to_string(m.decode));
    case Stage::Filter:
    case Stage::Transfer:
      return std::string(reference::to_string(m.filter));
    case Stage::Layer:
      return std::string(reference::to_string(m.layer));
    case Stage::Blend:
      return std::string(reference::to_string(m.blend));
    case Stage::Output:
      return std::string(reference::to_string(m.output));
    case Stage::Fp32:
      return std::string(reference::to_string(m.fp32));
    default:
      return "";
  }
}

DriverIdentification identify_driver(const std::vector<ProbeResult>& results) {
  DriverIdentification id;
  for (const auto& r : results) {
    if (r.stage == reference::Stage::None) continue;
    auto it = std::find_if(id.stages.begin(), id.stages.end(), [&](const StageMatch& s) { return s.stage == r.stage; });
    if (it == id.stages.end()) {
      id.stages.push_back({r.stage, r.matched, r.closest, r.closest_mismatches});
      continue;
    }
    // Two probes of one stage (bilinear and trilinear): a model matches the stage if it matches both.
    std::vector<std::string> both;
    for (const auto& m : it->matched)
      if (std::find(r.matched.begin(), r.matched.end(), m) != r.matched.end()) both.push_back(m);
    it->matched = both;
    if (r.closest_mismatches > it->closest_mismatches) {
      it->closest = r.closest;
      it->closest_mismatches = r.closest_mismatches;
    }
  }
  for (const auto& row : reference::kDriverModels) {
    uint32_t differ = 0;
    std::string names;
    for (const auto& s : id.stages) {
      const std::string want = stage_model(row, s.stage);
      if (std::find(s.matched.begin(), s.matched.end(), want) == s.matched.end()) {
        ++differ;
        names += (names.empty() ? "" : ", ") + std::string(reference::to_string(s.stage));
      }
    }
    if (!id.closest || differ < id.differing_stages) {
      id.closest = &row;
      id.differing_stages = differ;
      id.differing = names;
    }
  }
  if (id.closest && id.differing_stages == 0 && !id.stages.empty()) id.model = id.closest;
  return id;
}

std::string DriverIdentification::summary() const {
  if (model) return "driver model " + std::string(model->name) + ": every measured stage matches bit for bit";
  if (!closest) return "no stage was measured";
  return "no driver model matches every stage; closest: " + std::string(closest->name) + " (" +
         std::to_string(differing_stages) + " stage(s) differ: " + differing + ")";
}

}  // namespace pvtc::gpu
