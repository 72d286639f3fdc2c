// The probe table's GL half: each row of kProbeRows (probe_rows.h) joined by name to the function that runs
// it on a GL context. Apart from the verdicts (probe_result.cpp, GL-free: the conformance runner and the
// reports use them without a context).
#include <stdexcept>

#include "gpu/probe.h"

namespace pvtc::gpu {

// Defined in probe_*.cpp: each fills the result new_result(row) made (its name, summary and stage).
void probe_bilinear(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_trilinear(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_layer(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_transfer(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_blend(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_s3tc(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_astc(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_fp32(GlContext&, const ProbeOptions&, ProbeResult&);
void probe_output(GlContext&, const ProbeOptions&, ProbeResult&);

namespace {

using Measure = void (*)(GlContext&, const ProbeOptions&, ProbeResult&);

struct Runner {
  std::string_view name;
  Measure measure;
};
constexpr Runner kRunners[] = {
    {"bilinear", probe_bilinear}, {"trilinear", probe_trilinear}, {"layer", probe_layer},
    {"transfer", probe_transfer}, {"output", probe_output},       {"blend", probe_blend},
    {"s3tc", probe_s3tc},         {"astc", probe_astc},           {"fp32", probe_fp32},
};

constexpr bool every_row_runs() {
  if (std::size(kRunners) != std::size(kProbeRows)) return false;
  for (const ProbeRow& row : kProbeRows) {
    int n = 0;
    for (const Runner& r : kRunners) n += r.name == row.name;
    if (n != 1) return false;
  }
  return true;
}
static_assert(every_row_runs(), "every row of kProbeRows needs exactly one function here");

}  // namespace

const std::vector<ProbeInfo>& probes() {
  static const std::vector<ProbeInfo> list = [] {
    std::vector<ProbeInfo> out;
    for (const ProbeRow& row : kProbeRows)
      for (const Runner& r : kRunners)
        if (r.name == row.name)
          out.push_back({row.name, row.summary, [&row, m = r.measure](GlContext& ctx, const ProbeOptions& opt) {
                           ProbeResult res = new_result(row);
                           m(ctx, opt, res);
                           return res;
                         }});
    return out;
  }();
  return list;
}

const ProbeInfo* find_probe(std::string_view name) {
  for (const auto& p : probes())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace pvtc::gpu
