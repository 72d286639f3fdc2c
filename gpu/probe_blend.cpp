// Probes of the fragment output conversion and of blending into RGBA8. Output: the shader writes floats in
// and around [0, 1] (exact halves among them) with blending off. Blend: the shader writes a known source
// (an 8-bit value as k · fp32(1/255)) over a known destination; every (destination, 255 − source alpha)
// pair of the products M(a, b) is covered, then random texels; fixed8 (llvmpipe) against float32 (softpipe:
// a float destination, converted once by its output conversion).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "gpu/gl_error.h"
#include "gpu/probe.h"
#include "gpu/sample_pass.h"
#include "reference/blend.h"
#include "reference/output_conversion.h"

namespace pvtc::gpu {
namespace {

using reference::Texel;

std::array<float, 4> as_floats(const Texel& t) {
  return {reference::unorm8_to_float(t[0]), reference::unorm8_to_float(t[1]), reference::unorm8_to_float(t[2]),
          reference::unorm8_to_float(t[3])};
}

// round(a·b/255): the "ideal" blender, shown for contrast.
uint8_t mul_rounded(uint8_t a, uint8_t b) { return uint8_t((2 * a * b + 255) / 510); }

}  // namespace

void probe_output(GlContext&, const ProbeOptions& opt, ProbeResult& r) {
  std::mt19937_64 rng(opt.seed + 8);
  {
    SamplePass pass;
    pass.body = "  o_color = in0;";
    std::uniform_real_distribution<float> u(-0.1f, 1.1f);
    std::uniform_int_distribution<int> k(0, 254);
    for (uint32_t i = 0; i < opt.samples; ++i) {
      if (i % 2)
        pass.inputs.push_back({u(rng), u(rng), u(rng), u(rng)});
      else
        pass.inputs.push_back({(k(rng) + 0.5f) / 255.0f, (k(rng) + 0.5f) / 255.0f, k(rng) * (1.0f / 255.0f), u(rng)});
    }
    const auto got = run_sample_pass(pass);
    CaseRecorder rec("output conversion vs clamp(RNE(x * 255))", reference::OutputModel::NearestEven);
    CaseRecorder trunc("output conversion vs clamp(floor(x * 255 + 0.5))", std::nullopt);
    for (size_t i = 0; i < got.size(); ++i) {
      const auto& x = pass.inputs[i];
      const auto describe = [&] {
        char buf[96];
        std::snprintf(buf, sizeof buf, "x = (%.9g, %.9g, %.9g, %.9g)", x[0], x[1], x[2], x[3]);
        return std::string(buf);
      };
      rec.add(got[i],
              {reference::unorm8_from_float(x[0]), reference::unorm8_from_float(x[1]),
               reference::unorm8_from_float(x[2]), reference::unorm8_from_float(x[3])},
              describe);
      const auto half_up = [](float v) { return uint8_t(std::clamp(std::floor(v * 255.0f + 0.5f), 0.0f, 255.0f)); };
      trunc.add(got[i], {half_up(x[0]), half_up(x[1]), half_up(x[2]), half_up(x[3])}, describe);
    }
    r.cases.push_back(rec.finish());
    r.cases.push_back(trunc.finish());
  }
  settle(r, {reference::OutputModel::NearestEven});
}

void probe_blend(GlContext&, const ProbeOptions& opt, ProbeResult& r) {
  std::mt19937_64 rng(opt.seed + 4);

  for (bool premultiplied : {true, false}) {
    std::vector<Texel> src, dst;
    for (uint32_t i = 0; i < 65536; ++i) {  // every (d, s_a) pair, random source colour
      const uint8_t d = uint8_t(i & 255), sa = uint8_t(i >> 8);
      src.push_back({uint8_t(rng()), uint8_t(rng()), uint8_t(rng()), sa});
      dst.push_back({d, d, uint8_t(255 - d), d});
    }
    for (uint32_t i = 0; i < opt.samples; ++i) {
      src.push_back({uint8_t(rng()), uint8_t(rng()), uint8_t(rng()), uint8_t(rng())});
      dst.push_back({uint8_t(rng()), uint8_t(rng()), uint8_t(rng()), uint8_t(rng())});
    }
    SamplePass pass;
    pass.body = "  o_color = in0;";
    for (const auto& s : src) pass.inputs.push_back(as_floats(s));
    pass.destination = dst;
    pass.src_factor = premultiplied ? GL_ONE : GL_SRC_ALPHA;
    pass.dst_factor = GL_ONE_MINUS_SRC_ALPHA;
    const auto got = run_sample_pass(pass);
    const std::string name = premultiplied ? "(ONE, ONE_MINUS_SRC_ALPHA)" : "(SRC_ALPHA, ONE_MINUS_SRC_ALPHA)";
    CaseRecorder model(name + " vs fixed8 M(a, b) model", reference::BlendModel::Fixed8);
    CaseRecorder model_f32(name + " vs float32 model", reference::BlendModel::Float32);
    CaseRecorder ideal(name + " vs round(a*b/255)", std::nullopt);
    for (size_t i = 0; i < got.size(); ++i) {
      const Texel& s = src[i];
      const Texel& d = dst[i];
      const auto describe = [&] { return "src " + to_string(s) + " over dst " + to_string(d); };
      model.add(got[i], premultiplied ? reference::blend_premultiplied_over(s, d) : reference::blend_alpha_over(s, d),
                describe);
      const reference::ColorF fs = reference::to_float(s), fd = reference::to_float(d);
      model_f32.add(got[i],
                    reference::to_unorm8_two_step(premultiplied ? reference::blend_premultiplied_over_f32(fs, fd)
                                                                : reference::blend_alpha_over_f32(fs, fd)),
                    describe);
      Texel want;
      for (int c = 0; c < 4; ++c) {
        const int a = premultiplied ? s[c] : mul_rounded(s[c], s[3]);
        want[c] = uint8_t(std::min(255, a + mul_rounded(d[c], uint8_t(255 - s[3]))));
      }
      ideal.add(got[i], want, describe);
    }
    r.cases.push_back(model.finish());
    r.cases.push_back(model_f32.finish());
    r.cases.push_back(ideal.finish());
  }
  settle(r, {reference::BlendModel::Fixed8, reference::BlendModel::Float32});
}

}  // namespace pvtc::gpu
