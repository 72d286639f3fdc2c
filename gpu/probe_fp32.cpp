// Probe of fp32 shader arithmetic: does the driver fuse a*b + c into one rounding (SPEC §7)? Inputs are
// chosen where the fused and the unfused results differ; the shader returns the result's bits as four bytes.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "gpu/probe.h"
#include "gpu/sample_pass.h"

namespace pvtc::gpu {
namespace {

using reference::Texel;

Texel bytes_of(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return {uint8_t(u), uint8_t(u >> 8), uint8_t(u >> 16), uint8_t(u >> 24)};
}

float unfused(float a, float b, float c) {
  const float p = a * b;  // rounded: the build uses -ffp-contract=off
  return p + c;
}

}  // namespace

void probe_fp32(GlContext& ctx, const ProbeOptions& opt, ProbeResult& r) {
  std::mt19937_64 rng(opt.seed + 7);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  std::vector<std::array<float, 4>> inputs;
  while (inputs.size() < opt.samples) {
    const float a = u(rng), b = u(rng), c = u(rng);
    if (std::fma(a, b, c) != unfused(a, b, c)) inputs.push_back({a, b, c, 0});
  }
  struct Variant {
    const char* name;
    const char* expr;
    bool must_match;
  };
  const Variant variants[] = {
      {"precise a*b + c", "precise float p = in0.x * in0.y; precise float v = p + in0.z;", true},
      {"a*b + c (no precise)", "float v = in0.x * in0.y + in0.z;", false},
      {"fma(a, b, c)", "precise float v = fma(in0.x, in0.y, in0.z);", false},
  };
  for (const auto& var : variants) {
    if (!ctx.info().features.precise && std::string_view(var.name).rfind("fma", 0) == 0) {
      r.notes.push_back("fma() needs GLSL 4.00 or ARB_gpu_shader5, which this context lacks: not run");
      continue;
    }
    SamplePass pass;
    pass.body = std::string("  ") + var.expr +
                "\n  uint bits = floatBitsToUint(v);\n"
                "  o_color = vec4(uvec4(bits & 255u, (bits >> 8) & 255u, (bits >> 16) & 255u, bits >> 24)) / 255.0;";
    pass.inputs = inputs;
    const auto got = run_sample_pass(pass);
    CaseRecorder vs_unfused(
        std::string(var.name) + " vs unfused",
        var.must_match ? std::optional<reference::StageModel>(reference::Fp32Model::Unfused) : std::nullopt);
    CaseRecorder vs_fused(
        std::string(var.name) + " vs fused",
        var.must_match ? std::optional<reference::StageModel>(reference::Fp32Model::Fused) : std::nullopt);
    for (size_t i = 0; i < inputs.size(); ++i) {
      const auto& x = inputs[i];
      const auto describe = [&] {
        char buf[96];
        std::snprintf(buf, sizeof buf, "(a, b, c) = (%.9g, %.9g, %.9g)", x[0], x[1], x[2]);
        return std::string(buf);
      };
      vs_unfused.add(got[i], bytes_of(unfused(x[0], x[1], x[2])), describe);
      vs_fused.add(got[i], bytes_of(std::fma(x[0], x[1], x[2])), describe);
    }
    r.cases.push_back(vs_unfused.finish());
    r.cases.push_back(vs_fused.finish());
  }
  r.notes.push_back("max |diff| is in bytes of the float's bit pattern; any mismatch means a different rounding");
  settle(r, {reference::Fp32Model::Unfused, reference::Fp32Model::Fused});
}

}  // namespace pvtc::gpu
