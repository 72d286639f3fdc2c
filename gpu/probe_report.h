// The JSON report of a probe run (`pvtc probe --json`, the Python module's probe()): the context it ran on,
// every probe's cases and the stage model it matched, the driver model they identify (gpu/probe.h
// identify_driver), and whether all passed. One definition for every caller.
#pragma once

#include <string>
#include <vector>

#include "gpu/context.h"
#include "gpu/probe.h"

namespace pvtc::gpu {

// Two-space indent, keys sorted (nlohmann-json); "passed" is true when every result passed.
std::string probe_report_json(const GlInfo& context, const std::vector<ProbeResult>& results);

}  // namespace pvtc::gpu
