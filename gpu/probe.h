// Driver probes: each asks the GL driver to do one stage of the pipeline (filter, layer selection, TF
// lookup, blend, S3TC decode) on known inputs and compares the result with the CPU model of reference/,
// bit for bit, recording matches, mismatches and the worst case. docs/probes.md says what each proves.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/context.h"
#include "reference/texel.h"

namespace pvtc::gpu {

// One comparison: a driver path against one model on one set of inputs.
struct ProbeCase {
  std::string name;          // e.g. "rgba8 13x7 clamp_to_edge vs llvmpipe model"
  bool must_match = true;    // false: informational (another model, shown for contrast)
  uint64_t samples = 0;
  uint64_t mismatches = 0;   // samples with any channel different
  int max_abs_diff = 0;      // over all channels, in LSB
  std::string worst;         // the worst sample: input, driver, model
  bool exact() const { return mismatches == 0; }
};

struct ProbeResult {
  std::string name;
  std::string summary;
  std::vector<ProbeCase> cases;
  std::vector<std::string> notes;  // conclusions (e.g. which decode profile matches)
  bool passed = false;             // every must_match case exact (and the probe's own verdict)
  const ProbeCase* find(std::string_view case_name) const;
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
  CaseRecorder(std::string name, bool must_match = true, int channels = 4);
  // `describe` is called only when this sample becomes the worst one.
  void add(const reference::Texel& driver, const reference::Texel& model, const std::function<std::string()>& describe);
  ProbeCase finish() { return std::move(c_); }

private:
  ProbeCase c_;
  int channels_;
};

std::string to_string(const reference::Texel& t);
// The verdict of a result: passed = every must_match case is exact.
void settle(ProbeResult& r);

}  // namespace pvtc::gpu
