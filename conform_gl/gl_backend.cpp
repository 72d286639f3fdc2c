// The OpenGL implementation under test: gpu/'s slice renderer and probes on one EGL context.
#include "conform_gl/gl_backend.h"

#include <map>

#include "gpu/context.h"
#include "gpu/probe.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "util/error.h"

namespace pvtc::conform_gl {
namespace {

class GlBackend final : public conform::Backend {
 public:
  explicit GlBackend(const gpu::ContextOptions& options) : ctx_(options) {}

  std::string description() const override {
    const gpu::GlInfo& i = ctx_.info();
    return "gl: " + i.renderer + ", OpenGL " + i.version + " (" + i.platform + ")";
  }

  std::vector<uint8_t> render(const reference::Scene& scene, Format format, Extent3 extent,
                              std::span<const uint8_t> payload, uint32_t channel) override {
    ctx_.make_current();
    gpu::GroupTexture texture(ctx_, format, extent);
    texture.upload(payload);
    gpu::SliceRenderer renderer(ctx_, scene);
    return renderer.render(texture, channel);
  }

  std::vector<uint8_t> uploaded(Format format, Extent3 extent, std::span<const uint8_t> payload) override {
    ctx_.make_current();
    gpu::GroupTexture texture(ctx_, format, extent);
    texture.upload(payload);
    return texture.read_back();
  }

  std::vector<reference::SliceReadout> readout(const reference::Scene& scene, Format format, Extent3 extent,
                                               std::span<const uint8_t> payload, uint32_t channel, uint32_t px,
                                               uint32_t py) override {
    ctx_.make_current();
    gpu::GroupTexture texture(ctx_, format, extent);
    texture.upload(payload);
    gpu::SliceRenderer renderer(ctx_, scene);
    return renderer.readout(texture, channel, px, py);
  }

  gpu::ProbeResult probe(const std::string& name, const gpu::ProbeOptions& opt) override {
    const gpu::ProbeInfo* p = gpu::find_probe(name);
    if (!p) throw UsageError("no probe named '" + name + "' (probes: " + gpu::probe_names() + ")");
    // A probe is a pure function of the driver and its options: run each once per driver.
    const std::string key = name + " " + std::to_string(opt.samples) + " " + std::to_string(opt.seed);
    if (auto it = probes_.find(key); it != probes_.end()) return it->second;
    ctx_.make_current();
    return probes_.emplace(key, p->run(ctx_, opt)).first->second;
  }

 private:
  gpu::GlContext ctx_;
  std::map<std::string, gpu::ProbeResult> probes_;
};

}  // namespace

std::unique_ptr<conform::Backend> make_backend(const gpu::ContextOptions& options) {
  return std::make_unique<GlBackend>(options);
}

}  // namespace pvtc::conform_gl
