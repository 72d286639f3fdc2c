// The arithmetic after the coordinate, per driver model, as one type per combination the reference can
// draw: the filter (sample_fetch.h), the transfer lookup, the blend and the framebuffer's colour type.
// Fixed8: llvmpipe (8-bit source and destination between blends). Float32: softpipe (float fetch and lookup,
// a float framebuffer tile, converted once when it is read back). render_frame() and trace_pixel() draw
// through the same pipeline; pipeline_kind() picks it from the row's filter and blend together and refuses a
// row whose combination none of them draws (never one stage's model for another's).
#pragma once

#include <cstdint>

#include "reference/blend.h"
#include "reference/driver_model.h"
#include "reference/fast_taps.h"
#include "reference/fixed8_color.h"
#include "reference/float32_filter.h"
#include "reference/sample_fetch.h"
#include "reference/transfer_table.h"

namespace pvtc::reference {

enum class PipelineKind : uint8_t { Fixed8, Float32 };

// The pipeline that draws `m`; UnsupportedError naming the stages for a row none draws (unknown stages,
// a fixed-point filter with a float framebuffer, a defect modelled on another filter).
PipelineKind pipeline_kind(const DriverModel& m);

struct Fixed8Pipeline {
  using Filter = Fixed8Filter;
  using Fetch = ShaderSampler<Filter>;
  using Color = Fixed8Color;  // the renderer's destination, four 16-bit lanes
  static constexpr bool kSkipsEmpty = true;
  static Color clear() { return {}; }
  static Color over(const Texel* table, float value, const Color& dst) { return fixed8_over(table, value, dst); }
  static Texel store(const Color& c) { return fixed8_texel(c); }
  // The same steps on plain values, for the trace (fixed8_color.h holds the two equal).
  using Source = Texel;
  using Dest = Texel;
  static Source lookup(const Texel* table, float value) { return transfer_lookup_fast(table, value); }
  static Dest blend(const Source& s, const Dest& d) { return blend_premultiplied_over(s, d); }
  static Dest clear_dest() { return {0, 0, 0, 0}; }
  static Texel shown(const Source& s) { return s; }  // as the fragment output writes it
  static Texel stored(const Dest& d) { return d; }   // as the framebuffer holds it after the frame
};

struct Float32Pipeline {
  using Filter = Float32Filter;
  using Fetch = ShaderSampler<Filter>;
  using Color = ColorF;
  // The empty-space jumps are proven for the fixed-point taps; this model renders every inside sample.
  static constexpr bool kSkipsEmpty = false;
  static Color clear() { return {0, 0, 0, 0}; }
  static Color over(const Texel* table, float value, const Color& dst) { return blend(lookup(table, value), dst); }
  static Texel store(const Color& c) { return to_unorm8_two_step(c); }
  using Source = ColorF;
  using Dest = ColorF;
  static Source lookup(const Texel* table, float value) {
    return transfer_lookup_f32(table, int32_t(kTransferTableSize), value);
  }
  static Dest blend(const Source& s, const Dest& d) { return blend_premultiplied_over_f32(s, d); }
  static Dest clear_dest() { return {0, 0, 0, 0}; }
  static Texel shown(const Source& s) { return to_unorm8_two_step(s); }
  static Texel stored(const Dest& d) { return to_unorm8_two_step(d); }
};

}  // namespace pvtc::reference
