// Probe of GL_TEXTURE_2D_ARRAY layer selection: each layer is one constant colour, so the fetched colour
// names the layer the driver chose. Exact halves are where RNE(r) and floor(r + 0.5) disagree.
#include <cmath>
#include <cstdio>
#include <random>

#include "gpu/gl_error.h"
#include "gpu/gl_objects.h"
#include "gpu/probe.h"
#include "gpu/sample_pass.h"
#include "reference/layer_select.h"

namespace pvtc::gpu {
namespace {
reference::Texel layer_colour(uint32_t k) { return {uint8_t(k * 29 + 3), uint8_t(250 - k * 13), uint8_t(k), 255}; }
}  // namespace

void probe_layer(GlContext&, const ProbeOptions& opt, ProbeResult& r) {
  constexpr uint32_t kSize = 4, kLayers = 8;
  std::vector<uint8_t> texels;
  for (uint32_t k = 0; k < kLayers; ++k)
    for (uint32_t i = 0; i < kSize * kSize; ++i) {
      const auto c = layer_colour(k);
      texels.insert(texels.end(), c.begin(), c.end());
    }
  Texture tex = create_texture(GL_TEXTURE_2D_ARRAY);
  texture_storage(tex.get(), GL_TEXTURE_2D_ARRAY, GL_RGBA8, kSize, kSize, kLayers);
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  texture_image(tex.get(), GL_TEXTURE_2D_ARRAY, kSize, kSize, kLayers, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  texture_parameter(tex.get(), GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);

  // Exact halves from −1.5 to layers + 0.5, their neighbours one ulp away, then random layers.
  std::vector<float> layers;
  for (int k = -2; k <= int(kLayers); ++k) {
    const float h = float(k) + 0.5f;
    layers.insert(layers.end(), {h, std::nextafter(h, -100.0f), std::nextafter(h, 100.0f), float(k)});
  }
  std::mt19937_64 rng(opt.seed + 3);
  std::uniform_real_distribution<float> u(-1.0f, float(kLayers) + 1.0f);
  for (uint32_t i = 0; i < opt.samples / 16; ++i) layers.push_back(u(rng));

  for (GLenum filter : {GL_NEAREST, GL_LINEAR}) {
    texture_parameter(tex.get(), GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GLint(filter));
    texture_parameter(tex.get(), GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GLint(filter));
    SamplePass pass;
    pass.declarations = "uniform sampler2DArray u_tex;\n";
    pass.body = "  o_color = textureLod(u_tex, vec3(0.5, 0.5, in0.x), 0.0);";
    for (float l : layers) pass.inputs.push_back({l, 0, 0, 0});
    pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_2D_ARRAY); };
    const auto got = run_sample_pass(pass);
    const std::string f = filter == GL_LINEAR ? "linear" : "nearest";
    CaseRecorder rne(f + " vs RNE(r)", reference::LayerModel::NearestEven);
    CaseRecorder spec(f + " vs floor(r + 0.5) (GL spec)", reference::LayerModel::HalfUp);
    for (size_t i = 0; i < layers.size(); ++i) {
      const auto describe = [&] {
        char buf[48];
        std::snprintf(buf, sizeof buf, "r = %.9g", layers[i]);
        return std::string(buf);
      };
      rne.add(got[i], layer_colour(reference::select_layer(layers[i], kLayers)), describe);
      spec.add(got[i], layer_colour(reference::select_layer_gl_spec(layers[i], kLayers)), describe);
    }
    r.cases.push_back(rne.finish());
    r.cases.push_back(spec.finish());
  }
  settle(r, {reference::LayerModel::NearestEven, reference::LayerModel::HalfUp});
}

}  // namespace pvtc::gpu
