// The probe table's rows, without GL: each probe's name, the summary its result carries, the stage it
// measures and the frame stage a conformance run checks with it. `pvtc probe`, the conformance runner's
// identification and stage checks (conform/runner.cpp) and the reports all read these rows; the function that
// runs each on a GL context is joined to its row by name in probe_table.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "codec/format.h"
#include "reference/stage.h"

namespace pvtc::gpu {

// Which frames' stage checks run a probe: a block format's frames sample a 2D array of 8-bit texels (the
// bilinear filter, layer selection), decoded from S3TC (PVTC, E-PVTC) or ASTC blocks; a raw frame a 3D
// texture (the trilinear filter).
enum class ProbeFrames : uint8_t { Any, Blocks, Raw, S3tc, Astc };

struct ProbeRow {
  std::string_view name;
  std::string_view summary;
  reference::Stage stage;   // what it measures (ProbeResult::stage)
  reference::Stage checks;  // the stage of a differing frame it vouches for (fp32: the coordinates)
  ProbeFrames frames;
};

// In the order `pvtc probe` runs them.
inline constexpr ProbeRow kProbeRows[] = {
    {"bilinear", "RGBA8 GL_TEXTURE_2D via textureLod into an RGBA8 FBO", reference::Stage::Filter,
     reference::Stage::Filter, ProbeFrames::Blocks},
    {"trilinear", "R8 GL_TEXTURE_3D via textureLod, GL_LINEAR", reference::Stage::Filter, reference::Stage::Filter,
     ProbeFrames::Raw},
    {"layer", "GL_TEXTURE_2D_ARRAY layer selection", reference::Stage::Layer, reference::Stage::Layer,
     ProbeFrames::Blocks},
    {"transfer", "256-entry RGBA8 GL_TEXTURE_1D, GL_LINEAR, CLAMP_TO_EDGE", reference::Stage::Transfer,
     reference::Stage::Transfer, ProbeFrames::Any},
    {"output", "fragment output conversion to RGBA8, blending off", reference::Stage::Output, reference::Stage::Output,
     ProbeFrames::Any},
    {"blend", "RGBA8 blending", reference::Stage::Blend, reference::Stage::Blend, ProbeFrames::Any},
    {"s3tc", "DXT1/DXT3 decode on GL_TEXTURE_2D_ARRAY", reference::Stage::Decode, reference::Stage::Decode,
     ProbeFrames::S3tc},
    {"astc", "ASTC LDR decode on GL_TEXTURE_2D_ARRAY, every 2D footprint", reference::Stage::Decode,
     reference::Stage::Decode, ProbeFrames::Astc},
    {"fp32", "fp32 a*b + c in a fragment shader: fused or not", reference::Stage::Fp32, reference::Stage::Coordinates,
     ProbeFrames::Any},
};

// Whether a frame of format f has its `row.checks` stage checked with this probe.
inline bool checks_frame(const ProbeRow& row, Format f) {
  switch (row.frames) {
    case ProbeFrames::Any:
      return true;
    case ProbeFrames::Blocks:
      return f != Format::Raw;
    case ProbeFrames::Raw:
      return f == Format::Raw;
    case ProbeFrames::S3tc:
      return f == Format::PVTC || f == Format::EPVTC;
    case ProbeFrames::Astc:
      return is_astc(f);
  }
  return false;
}

// "bilinear, trilinear, ..." for help texts and messages.
std::string probe_names();

}  // namespace pvtc::gpu
