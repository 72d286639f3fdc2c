#include "gpu/probe_result.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "util/name_table.h"

namespace pvtc::gpu {

const ProbeCase* ProbeResult::find(std::string_view case_name) const {
  for (const auto& c : cases)
    if (c.name == case_name) return &c;
  return nullptr;
}

CaseRecorder::CaseRecorder(std::string name, std::optional<reference::StageModel> model, int channels,
                           reference::DefectSet defects)
    : channels_(channels) {
  c_.name = std::move(name);
  c_.role = !model ? CaseRole::Info : reference::is_bound(*model) ? CaseRole::Bound : CaseRole::Model;
  if (model) c_.model = reference::to_string(*model);
  c_.defects = defects;
}

namespace {
constexpr NameEntry<CaseRole> kCaseRoles[] = {
    {CaseRole::Model, "model"}, {CaseRole::Bound, "bound"}, {CaseRole::Info, "info"}};
}  // namespace

std::string_view to_string(CaseRole r) { return name_in(kCaseRoles, r, "info"); }

bool ProbeResult::model_matches(std::string_view model) const { return model_matches(model, {}); }

bool ProbeResult::model_matches(std::string_view model, reference::DefectSet defects) const {
  bool any = false;
  for (const auto& c : cases)
    if (c.role == CaseRole::Model && c.model == model && c.defects == defects) {
      if (!c.exact()) return false;
      any = true;
    }
  return any;
}

std::optional<reference::DefectSet> ProbeResult::defects_needed(std::string_view model) const {
  if (model_matches(model)) return reference::DefectSet{};
  for (const auto& m : matched_with_defects)
    if (m.model == model) return m.defects;
  return std::nullopt;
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

std::string probe_names() {
  std::string s;
  for (const ProbeRow& p : kProbeRows) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

ProbeResult new_result(const ProbeRow& row) {
  return new_result(std::string(row.name), std::string(row.summary), row.stage);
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

void settle(ProbeResult& r, const std::vector<reference::StageModel>& candidate_models) {
  // The cases carry their model's name (the reports' form): the verdicts compare names the table gives both.
  std::vector<std::string> candidates;
  for (const reference::StageModel& m : candidate_models) candidates.emplace_back(reference::to_string(m));
  r.matched.clear();
  r.closest.clear();
  r.closest_mismatches = UINT64_MAX;
  for (const auto& m : candidates) {
    uint64_t mismatches = 0;
    bool any = false;
    for (const auto& c : r.cases)
      if (c.role == CaseRole::Model && c.model == m && c.defects.empty()) {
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
  // The known defects the cases take the candidates with: present where the model matches only with them,
  // absent where the model matches alone and the model with them does not.
  r.matched_with_defects.clear();
  r.defects_absent = {};
  for (const auto& m : candidates) {
    std::vector<reference::DefectSet> sets;
    for (const auto& c : r.cases)
      if (c.role == CaseRole::Model && c.model == m && !c.defects.empty() &&
          std::find(sets.begin(), sets.end(), c.defects) == sets.end())
        sets.push_back(c.defects);
    const bool alone = std::find(r.matched.begin(), r.matched.end(), m) != r.matched.end();
    for (const reference::DefectSet& d : sets) {
      const bool with = r.model_matches(m, d);
      if (!alone && with) r.matched_with_defects.push_back({m, d});
      if (alone && !with) d.for_each([&](const reference::DriverDefect& x) { r.defects_absent.add(x.id); });
    }
  }
  for (const DefectMatch& m : r.matched_with_defects) {
    // Where the model alone differs, and by how much: the evidence a bug report quotes.
    std::string where;
    for (const auto& c : r.cases)
      if (c.role == CaseRole::Model && c.model == m.model && c.defects.empty() && !c.exact()) {
        where = c.name + ": " + std::to_string(c.mismatches) + " of " + std::to_string(c.samples) +
                " samples differ, max " + std::to_string(c.max_abs_diff) + " LSB; worst " + c.worst;
        break;
      }
    r.notes.push_back(std::string(reference::to_string(r.stage)) + " model " + m.model +
                      " matches bit for bit only with known defect " + m.defects.names() +
                      " (the model alone: " + where + ")");
  }
  r.defects_absent.for_each([&](const reference::DriverDefect& d) {
    r.notes.push_back("known defect " + std::string(d.name) + " is absent: the model alone matches every sample");
  });
  r.passed = !r.matched.empty();
  if (r.passed) {
    std::string names;
    for (const auto& m : r.matched) names += (names.empty() ? "" : ", ") + m;
    r.notes.push_back(std::string(reference::to_string(r.stage)) + " model matched bit for bit: " + names);
  } else if (!r.closest.empty() && r.matched_with_defects.empty()) {
    r.notes.push_back("no " + std::string(reference::to_string(r.stage)) + " model matches; closest: " + r.closest +
                      " (" + std::to_string(r.closest_mismatches) + " mismatching samples)");
  }
}

}  // namespace pvtc::gpu
