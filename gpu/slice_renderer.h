// The GL slice renderer (SPEC §6): view-aligned slices through one group texture, composited back to front
// with premultiplied colour, glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), into an RGBA8 framebuffer.
// Everything that decides a pixel is reproducible on the CPU with reference/ (docs/gpu.md, "The slice
// renderer"): each slice is one full-viewport triangle; the fragment computes its volume coordinate from
// gl_FragCoord and per-slice uniforms (reference/slice_geometry.h) in unfused fp32 and discards outside the
// volume; the 2D-array path interpolates layers with the 8-bit fixed-point weights in integers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "gpu/gl_objects.h"
#include "gpu/volume_texture.h"
#include "reference/scene.h"
#include "reference/slice_geometry.h"
#include "reference/slice_readout.h"

namespace pvtc::gpu {

// The shader's values a readout returns (reference/slice_readout.h: what the conformance runner sets against
// the reference without a GL context).
using reference::SliceReadout;

class SliceRenderer {
 public:
  // Only FramebufferFormat::RGBA8 is offered for now (UnsupportedError otherwise).
  SliceRenderer(GlContext& ctx, const reference::Scene& scene);
  // Renders step `channel` (0..2 for PVTC/E-PVTC, 0 for raw) of the group in `texture`. Returns
  // width × height RGBA8 pixels, row 0 at the bottom (GL's order; reference/ indexes pixels the same way).
  std::vector<uint8_t> render(const GroupTexture& texture, uint32_t channel);
  // The same without waiting for the GPU or reading back (the player's per-frame path); read_rgba8() reads.
  void draw(const GroupTexture& texture, uint32_t channel);
  std::vector<uint8_t> read_rgba8() const { return target_.read_rgba8(); }
  // The intermediate values of every slice (index 0: farthest) at pixel (px, py) (row 0 at the bottom),
  // from the same shader code as draw() compiled with READOUT (docs/gpu.md, "Readouts"). Slice k is fragment
  // k of an n × 1 target, its coordinate computed from (px, py)'s centre, so each value is the one the
  // frame's fragment computes.
  std::vector<SliceReadout> readout(const GroupTexture& texture, uint32_t channel, uint32_t px, uint32_t py);
  // The framebuffer object draw() renders into (the player blits it into its window).
  GLuint framebuffer() const { return target_.framebuffer(); }

  // Turns the view: recomputes the slice geometry and re-uploads the slice origins; the programs stay.
  // A frame after set_rotation(r) equals a frame of a renderer built for a scene with rotation r.
  void set_rotation(const std::array<double, 3>& rotation_deg);

  const reference::Scene& scene() const { return scene_; }
  const reference::SliceGeometry& geometry() const { return geometry_; }

 private:
  const Program& program_for(Format format, Layout layout, uint32_t channel, bool readout);
  // Binds the program, the textures and every uniform of a draw; returns the program.
  GLuint use_program(const GroupTexture& texture, uint32_t channel, bool readout);
  void upload_slices();

  GlContext& ctx_;
  reference::Scene scene_;
  reference::SliceGeometry geometry_;
  Texture transfer_;
  Buffer slices_;          // the slices' base points, RGBA32F
  Texture slice_texture_;  // slices_ as a buffer texture
  RenderTarget target_;
  VertexArray vao_;
  // [readout][VTC texture][raw, one channel (PVTC, ASTC), E-PVTC][channel], built on first use: an ASTC group
  // is sampled as a PVTC one (the step's channel of a 2D array), with up to four channels.
  Program programs_[2][2][3][4];
};

}  // namespace pvtc::gpu
