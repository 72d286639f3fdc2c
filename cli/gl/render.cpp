// pvtc render --renderer gl: one frame of a group through the OpenGL slice renderer (SPEC §6).
#include "cli/gl/module.h"
#include "cli/laps.h"
#include "gpu/gl.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"

namespace pvtc::cli {

RenderedFrame gl::render(const GlFrameRequest& r) {
  Laps laps;
  RenderedFrame f;
  gpu::GlContext ctx(r.context);
  gpu::GroupTexture texture(ctx, r.format, r.extent, r.vtc ? Layout::VtcBricks : Layout::BlockArray);
  gpu::SliceRenderer renderer(ctx, *r.scene);
  f.stages.emplace_back("context", laps.lap());  // EGL context, texture and shader set-up
  texture.upload(r.payload);
  glFinish();  // stage times cross the GPU (SPEC §10)
  f.stages.emplace_back("upload", laps.lap());
  f.rgba = renderer.render(texture, r.channel);
  f.stages.emplace_back("render", laps.lap());
  f.note = " (render: the first frame, shader compilation and readback included)";
  f.device = ctx.info().renderer;
  return f;
}

}  // namespace pvtc::cli
