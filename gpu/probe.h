// Driver probes: each asks the GL driver to do one stage of the pipeline (filter, layer selection, TF
// lookup, blend, output conversion, S3TC decode, fp32 arithmetic) on known inputs and compares the result
// with each candidate CPU model of that stage in reference/ (driver_model.h), bit for bit, recording
// matches, mismatches and the worst case; the probe then names the model that matches, or the closest.
// identify_driver() puts the stages together into a row of reference::kDriverModels. docs/probes.md says
// what each proves.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/context.h"
#include "reference/driver_model.h"
#include "reference/stage.h"
#include "reference/texel.h"

namespace pvtc::gpu {

// What a probe case decides, whatever its display name says: verdicts read the role and the model, never
// the name, so renaming a case changes no verdict.
enum class CaseRole : uint8_t {
  Model,  // decides whether the driver is `model` (every Model case of a model exact: it matches)
  Bound,  // decides whether the driver stays within the stage's bounds (dEQP-style, D3D11)
  Info,   // shown for contrast; decides nothing
};
std::string_view to_string(CaseRole r);                     // "model", "bound", "info"
inline constexpr std::string_view kBoundsModel = "bounds";  // ProbeCase::model of a Bound case

// One comparison: a driver path against one model on one set of inputs.
struct ProbeCase {
  std::string name;  // e.g. "rgba8 13x7 linear clamp_to_edge vs fixed8 model"
  // The stage model this case holds the driver to (e.g. "fixed8", "float32", "rne", a decode profile's
  // name; kBoundsModel for a bound check); empty: informational, shown for contrast.
  std::string model;
  // The known defects (reference/driver_defect.h) the model is taken with; empty: the model alone.
  reference::DefectSet defects;
  CaseRole role = CaseRole::Model;
  bool must_match() const { return role != CaseRole::Info; }  // the case decides something
  uint64_t samples = 0;
  uint64_t mismatches = 0;  // samples with any channel different
  int max_abs_diff = 0;     // over all channels, in LSB
  std::string worst;        // the worst sample: input, driver, model
  bool exact() const { return mismatches == 0; }
};

// A stage model and the known defects it needs to explain the driver (empty: the model alone).
struct DefectMatch {
  std::string model;
  reference::DefectSet defects;
};

struct ProbeResult {
  std::string name;
  std::string summary;
  std::vector<ProbeCase> cases;
  std::vector<std::string> notes;  // conclusions (e.g. which decode profile matches)
  // A candidate model matched by itself (decode: a profile, or the D3D11 bound). A model that matches only
  // with a known defect does not pass: the driver is wrong there, in a way the tool knows.
  bool passed = false;
  reference::Stage stage = reference::Stage::None;  // what it measures (decode, filter, layer, ...)
  std::vector<std::string> matched;                 // the candidate models every decisive case of which is exact
  // The candidates that match only with known defects: every case of the model with those defects is exact,
  // a case of the model alone is not. The defects are present in this driver.
  std::vector<DefectMatch> matched_with_defects;
  // Defects this probe holds a model to that it found absent: the model alone matched, and a case of the
  // model with the defect did not (the defect was fixed).
  reference::DefectSet defects_absent;
  std::string closest;  // the candidate with the fewest mismatching samples (= matched[0] if any)
  uint64_t closest_mismatches = 0;
  const ProbeCase* find(std::string_view case_name) const;
  // Whether every decisive case of `model` alone is exact (false when the probe has none for it).
  bool model_matches(std::string_view model) const;
  // Whether every case of `model` with exactly `defects` is exact (false when the probe has none).
  bool model_matches(std::string_view model, reference::DefectSet defects) const;
  // The defects `model` needs here: empty when it matches alone, nullopt when it matches with none.
  std::optional<reference::DefectSet> defects_needed(std::string_view model) const;
  // Whether every Bound case is exact (false when the probe has none).
  bool bounds_match() const;
};

struct ProbeOptions {
  uint64_t seed = 1;
  uint32_t samples = 65536;  // random samples per case
};

struct ProbeInfo {
  std::string_view name;
  std::string_view summary;
  std::function<ProbeResult(GlContext&, const ProbeOptions&)> run;
};

// All probes, in the order they are run.
const std::vector<ProbeInfo>& probes();
// nullptr if there is none of that name.
const ProbeInfo* find_probe(std::string_view name);

// Accumulates one case: compare a driver texel with the model's over the first `channels` channels.
class CaseRecorder {
 public:
  // `model`: the stage model compared against (ProbeCase::model, role Model; kBoundsModel: role Bound);
  // empty: informational (role Info). `defects`: the known defects the model is taken with.
  CaseRecorder(std::string name, std::string model, int channels = 4, reference::DefectSet defects = {});
  // `describe` is called only when this sample becomes the worst one.
  void add(const reference::Texel& driver, const reference::Texel& model, const std::function<std::string()>& describe);
  ProbeCase finish() { return std::move(c_); }

 private:
  ProbeCase c_;
  int channels_;
};

ProbeResult new_result(std::string name, std::string summary, reference::Stage stage);
std::string to_string(const reference::Texel& t);
// The verdict of a result: which of the `candidates` match alone and which only with known defects, the
// defects found absent, the closest; passed = one matched alone.
void settle(ProbeResult& r, const std::vector<std::string>& candidates);

// The stage models the probes measured, put together: the row of reference::kDriverModels whose every
// measured stage matches (nullptr if none does), else the closest row and how many stages differ.
struct StageMatch {
  reference::Stage stage = reference::Stage::None;
  std::vector<std::string> matched;       // the stage's models that matched alone
  std::vector<DefectMatch> with_defects;  // ... and those that matched only with known defects
  reference::DefectSet absent;            // defects its probes found absent
  std::string closest;
  uint64_t closest_mismatches = 0;
};
struct DriverIdentification {
  std::vector<StageMatch> stages;  // in probe order, one per stage measured
  // The row whose every measured stage matches, alone or with the row's own known defects.
  const reference::DriverModel* model = nullptr;
  const reference::DriverModel* closest = nullptr;
  uint32_t differing_stages = 0;  // of `closest`
  std::string differing;          // their names, comma separated
  reference::DefectSet defects;   // the row's defects the probes found present
  reference::DefectSet absent;    // the row's defects the probes found absent (fixed)
  std::string summary() const;    // one sentence
  // The row the reference follows for this driver: `model` (else `closest`) with its defects, less those
  // found absent; nullopt when no row was measured.
  std::optional<reference::DriverModel> reference_row() const;
};
DriverIdentification identify_driver(const std::vector<ProbeResult>& results);
// The row the reference follows for a --driver when no probe says otherwise: softpipe's for softpipe,
// llvmpipe's for llvmpipe and for auto (what Mesa gives where there is no GPU).
const reference::DriverModel& default_model(MesaDriver driver);
// The model name a driver model row gives `stage` ("" where the row has nothing to say about it).
std::string stage_model(const reference::DriverModel& m, reference::Stage stage);

}  // namespace pvtc::gpu
