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

CaseRecorder::CaseRecorder(std::string name, std::string model, int channels, reference::DefectSet defects)
    : channels_(channels) {
  c_.name = std::move(name);
  c_.role = model.empty() ? CaseRole::Info : model == kBoundsModel ? CaseRole::Bound : CaseRole::Model;
  c_.model = std::move(model);
  c_.defects = defects;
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
      id.stages.push_back(
          {r.stage, r.matched, r.matched_with_defects, r.defects_absent, r.closest, r.closest_mismatches});
      continue;
    }
    // Two probes of one stage (bilinear and trilinear): a model matches the stage if it matches both, alone
    // or with the union of the defects each needs.
    std::vector<std::string> both;
    std::vector<DefectMatch> with;
    const auto needed = [](const StageMatch& s, const std::string& m) -> std::optional<reference::DefectSet> {
      if (std::find(s.matched.begin(), s.matched.end(), m) != s.matched.end()) return reference::DefectSet{};
      for (const DefectMatch& d : s.with_defects)
        if (d.model == m) return d.defects;
      return std::nullopt;
    };
    std::vector<std::string> models = it->matched;
    for (const DefectMatch& d : it->with_defects) models.push_back(d.model);
    for (const std::string& m : models) {
      const auto a = needed(*it, m), b = r.defects_needed(m);
      if (!a || !b) continue;
      reference::DefectSet u = *a;
      b->for_each([&](const reference::DriverDefect& d) { u.add(d.id); });
      if (u.empty())
        both.push_back(m);
      else
        with.push_back({m, u});
    }
    it->matched = both;
    it->with_defects = with;
    r.defects_absent.for_each([&](const reference::DriverDefect& d) { it->absent.add(d.id); });
    if (r.closest_mismatches > it->closest_mismatches) {
      it->closest = r.closest;
      it->closest_mismatches = r.closest_mismatches;
    }
  }
  for (const auto& row : reference::kDriverModels) {
    uint32_t differ = 0;
    std::string names;
    reference::DefectSet shown, absent;
    for (const auto& s : id.stages) {
      const std::string want = stage_model(row, s.stage);
      bool ok = std::find(s.matched.begin(), s.matched.end(), want) != s.matched.end();
      for (const DefectMatch& d : s.with_defects)
        if (!ok && d.model == want && row.defects.contains(d.defects)) {  // the row's own known defects
          ok = true;
          d.defects.for_each([&](const reference::DriverDefect& x) { shown.add(x.id); });
        }
      s.absent.for_each([&](const reference::DriverDefect& x) {
        if (row.defects.has(x.id)) absent.add(x.id);
      });
      if (!ok) {
        ++differ;
        names += (names.empty() ? "" : ", ") + std::string(reference::to_string(s.stage));
      }
    }
    if (!id.closest || differ < id.differing_stages) {
      id.closest = &row;
      id.differing_stages = differ;
      id.differing = names;
      id.defects = shown;
      id.absent = absent;
    }
  }
  if (id.closest && id.differing_stages == 0 && !id.stages.empty()) id.model = id.closest;
  return id;
}

std::optional<reference::DriverModel> DriverIdentification::reference_row() const {
  const reference::DriverModel* row = model ? model : closest;
  if (!row || stages.empty()) return std::nullopt;
  return row->without(absent);
}

std::string DriverIdentification::summary() const {
  std::string known;
  defects.for_each([&](const reference::DriverDefect& d) {
    known += std::string(known.empty() ? ", with known defect " : ", ") + std::string(d.name) + " (" +
             std::string(reference::to_string(d.stage)) + ")";
  });
  absent.for_each([&](const reference::DriverDefect& d) {
    known += "; known defect " + std::string(d.name) + " no longer shows (its stage matches without it)";
  });
  if (model) return "driver model " + std::string(model->name) + ": every measured stage matches bit for bit" + known;
  if (!closest) return "no stage was measured";
  return "no driver model matches every stage; closest: " + std::string(closest->name) + " (" +
         std::to_string(differing_stages) + " stage(s) differ: " + differing + ")" + known;
}

}  // namespace pvtc::gpu
