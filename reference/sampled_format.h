// How the reference samples each format's groups. An ASTC group is sampled as a PVTC one: the step's channel
// (R, G, B or A) of a 2D array, bilinear per layer, layers interpolated in the shader, no CCC — Mesa's software
// drivers decode ASTC to RGBA8 at upload (docs/driver-models.md, "ASTC"), so after the decode it is an 8-bit
// texture like the others. The decode is the only stage that differs, and the driver row's profile names it.
#pragma once

#include "codec/format.h"
#include "codec/volume.h"

namespace pvtc::reference {

// The format whose sampling arithmetic a group of format f goes through (Raw, PVTC or EPVTC).
inline Format sampled_format(Format f) { return is_astc(f) ? Format::PVTC : f; }

// The texture the reference samples: padded_extent() in x and y, and the true depth, so the padding layers of
// a 3D ASTC footprint are never sampled (layer taps clamp to Z − 1 as the 2D array's do). Texels are stored
// z-major, so these are the first layers of the decoded padded group.
inline Extent3 sampled_texture(Format f, Extent3 e) {
  Extent3 t = padded_extent(f, e);
  if (f != Format::Raw) t.z = e.z;
  return t;
}

}  // namespace pvtc::reference
