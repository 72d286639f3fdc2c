// Driver probes: each asks the GL driver to do one stage of the pipeline (filter, layer selection, TF
// lookup, blend, output conversion, S3TC decode, fp32 arithmetic) on known inputs and compares the result
// with each candidate CPU model of that stage in reference/ (stage_model.h), bit for bit, recording
// matches, mismatches and the worst case; the probe then names the model that matches, or the closest.
// identify_driver() puts the stages together into a row of reference::kDriverModels. docs/probes.md says
// what each proves. The results and the identification need no GL (probe_result.h, driver_identification.h);
// this header adds running a probe on a context.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "gpu/context.h"
#include "gpu/driver_identification.h"
#include "gpu/probe_result.h"
#include "gpu/probe_rows.h"

namespace pvtc::gpu {

struct ProbeInfo {
  std::string_view name;     // the row's (probe_rows.h)
  std::string_view summary;  // the row's
  std::function<ProbeResult(GlContext&, const ProbeOptions&)> run;
};

// All probes, in the order of kProbeRows.
const std::vector<ProbeInfo>& probes();
// nullptr if there is none of that name.
const ProbeInfo* find_probe(std::string_view name);

}  // namespace pvtc::gpu
