// The player's renderer: gpu::SliceRenderer's view-aligned slices and arithmetic (docs/gpu.md, "The slice
// renderer"), with a view that changes every frame. SliceRenderer fixes its view when it is built and
// builds its programs per instance, so a turning view would recompile shaders every frame; this one
// builds them once and re-uploads only the slice origins (reference::slice_geometry) when the view turns.
// A frame equals SliceRenderer::render's image for the same scene, pixel for pixel (player_test.cpp).
// render() does not wait for the GPU and reads nothing back; read_rgba8() does.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "gpu/gl_objects.h"
#include "gpu/volume_texture.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"

namespace pvtc::player {

class ViewRenderer {
public:
  // Only RGBA8 framebuffers (UnsupportedError otherwise); the scene's rotation is the first view.
  ViewRenderer(gpu::GlContext& ctx, const reference::Scene& scene);
  void set_rotation(const std::array<double, 3>& rotation_deg);
  // Draws step `channel` of the group in `texture` with the current view.
  void render(const gpu::GroupTexture& texture, uint32_t channel);
  std::vector<uint8_t> read_rgba8() const { return target_.read_rgba8(); }
  const reference::Scene& scene() const { return scene_; }

private:
  GLuint program_for(Format format, uint32_t channel);

  reference::Scene scene_;
  reference::SliceGeometry geometry_;
  gpu::Texture transfer_;
  gpu::Buffer slices_;
  gpu::RenderTarget target_;
  gpu::VertexArray vao_;
  gpu::Program programs_[3][3];  // [format][channel], built on first use
};

}  // namespace pvtc::player
