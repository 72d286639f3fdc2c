#include "gpu/probe.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace pvtc::gpu {

// Defined in probe_*.cpp.
ProbeResult probe_bilinear(GlContext&, const ProbeOptions&);
ProbeResult probe_trilinear(GlContext&, const ProbeOptions&);
ProbeResult probe_layer(GlContext&, const ProbeOptions&);
ProbeResult probe_transfer(GlContext&, const ProbeOptions&);
ProbeResult probe_blend(GlContext&, const ProbeOptions&);
ProbeResult probe_s3tc(GlContext&, const ProbeOptions&);
ProbeResult probe_fp32(GlContext&, const ProbeOptions&);

const std::vector<ProbeInfo>& probes() {
  static const std::vector<ProbeInfo> list = {
      {"bilinear", "RGBA8 2D textureLod, GL_LINEAR/GL_NEAREST, CLAMP_TO_EDGE and REPEAT, vs the 8-bit fixed-point model",
       probe_bilinear},
      {"trilinear", "R8 GL_TEXTURE_3D textureLod, GL_LINEAR, vs the fixed-point model (x, y, then z)", probe_trilinear},
      {"layer", "GL_TEXTURE_2D_ARRAY layer selection at exact halves: RNE vs floor(r + 0.5)", probe_layer},
      {"transfer", "256-entry RGBA8 GL_TEXTURE_1D, GL_LINEAR, CLAMP_TO_EDGE (the TF lookup)", probe_transfer},
      {"blend", "RGBA8 blending (ONE, ONE_MINUS_SRC_ALPHA) and (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) vs M(a, b)",
       probe_blend},
      {"s3tc", "DXT1 (both modes) and DXT3 decode via texelFetch and glGetTexImage vs the decode profiles",
       probe_s3tc},
      {"fp32", "fp32 a*b + c with precise, without, and fma(): fused or not (the renderers need unfused)", probe_fp32},
  };
  return list;
}

const ProbeInfo* find_probe(std::string_view name) {
  for (const auto& p : probes())
    if (p.name == name) return &p;
  return nullptr;
}

const ProbeCase* ProbeResult::find(std::string_view case_name) const {
  for (const auto& c : cases)
    if (c.name == case_name) return &c;
  return nullptr;
}

CaseRecorder::CaseRecorder(std::string name, bool must_match, int channels) : channels_(channels) {
  c_.name = std::move(name);
  c_.must_match = must_match;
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

std::string to_string(const reference::Texel& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "(%d, %d, %d, %d)", t[0], t[1], t[2], t[3]);
  return buf;
}

void settle(ProbeResult& r) {
  r.passed = true;
  for (const auto& c : r.cases)
    if (c.must_match && !c.exact()) r.passed = false;
}

}  // namespace pvtc::gpu
