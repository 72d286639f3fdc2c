// The probe table: each probe's name, what it measures and the function that runs it on a GL context. Apart
// from probe.cpp's verdicts (GL-free: the conformance runner and the reports use them without a context).
#include "gpu/probe.h"

namespace pvtc::gpu {

// Defined in probe_*.cpp.
ProbeResult probe_bilinear(GlContext&, const ProbeOptions&);
ProbeResult probe_trilinear(GlContext&, const ProbeOptions&);
ProbeResult probe_layer(GlContext&, const ProbeOptions&);
ProbeResult probe_transfer(GlContext&, const ProbeOptions&);
ProbeResult probe_blend(GlContext&, const ProbeOptions&);
ProbeResult probe_s3tc(GlContext&, const ProbeOptions&);
ProbeResult probe_fp32(GlContext&, const ProbeOptions&);
ProbeResult probe_output(GlContext&, const ProbeOptions&);

const std::vector<ProbeInfo>& probes() {
  static const std::vector<ProbeInfo> list = {
      {"bilinear", "RGBA8 and S3TC 2D textureLod, GL_LINEAR/GL_NEAREST, CLAMP_TO_EDGE and REPEAT: fixed8 or float32",
       probe_bilinear},
      {"trilinear", "R8 GL_TEXTURE_3D textureLod, GL_LINEAR (x, y, then z): fixed8 or float32", probe_trilinear},
      {"layer", "GL_TEXTURE_2D_ARRAY layer selection at exact halves: RNE vs floor(r + 0.5)", probe_layer},
      {"transfer", "256-entry RGBA8 GL_TEXTURE_1D, GL_LINEAR, CLAMP_TO_EDGE (the TF lookup): fixed8 or float32",
       probe_transfer},
      {"output", "fragment output to RGBA8 without blending: clamp(RNE(x * 255)) or softpipe's two steps",
       probe_output},
      {"blend",
       "RGBA8 blending (ONE, ONE_MINUS_SRC_ALPHA) and (SRC_ALPHA, ONE_MINUS_SRC_ALPHA): fixed8 M(a, b) or "
       "float32",
       probe_blend},
      {"s3tc", "DXT1 (both modes) and DXT3 decode via texelFetch and glGetTexImage vs the decode profiles", probe_s3tc},
      {"fp32", "fp32 a*b + c with precise, without, and fma(): fused or not (the renderers need unfused)", probe_fp32},
  };
  return list;
}

const ProbeInfo* find_probe(std::string_view name) {
  for (const auto& p : probes())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace pvtc::gpu
