// How an ASTC LDR decoder turns the specification's 16-bit interpolation result C (0..65535 per channel)
// into the 8-bit texels the project compares: the one place where ASTC decoders legitimately differ
// (Khronos Data Format Specification, ASTC "Weight Application"; EXT_texture_compression_astc_decode_mode).
// Every model expands the 8-bit endpoints e to 16 bits as e·257 (linear LDR; sRGB is not used here) and
// interpolates C = (C0·(64−w) + C1·w + 32) >> 6; they differ only in the last step:
//   Astcenc           the reference ("ideal") model: what ARM's libastcenc 4.2 writes when it decompresses
//                     LDR to ASTCENC_TYPE_U8. It converts C to FP16 as the specification's decode_float16
//                     does (65535 → 1.0, otherwise C/65536 rounded toward zero) and stores that float as
//                     round-to-nearest(f·255). Checked texel for texel against the library (astc_decode_test).
//                     One deviation from the specification is kept, as the library has it: a partition with
//                     an HDR endpoint mode decodes to (254, 0, 254, 254), not magenta (its error endpoints
//                     expand to 0xFF00); the other models give magenta there, as the specification says.
//   DecodeModeUnorm8  EXT_texture_compression_astc_decode_mode with GL_RGBA8 (VK_EXT_astc_decode_mode's
//                     R8G8B8A8_UNORM): the top 8 bits of C, C >> 8. The Data Format Specification expands
//                     linear endpoints as e·257 in every decode mode (e·256 + 0x80 is sRGB's expansion).
//   Float16           the specification's default FP16 result (as Astcenc) converted to UNORM8 with
//                     round-to-nearest-even: what a GL implementation that decodes to half floats and then
//                     stores RGBA8 gives. It gives the same 8 bits as Astcenc for every C (f·255 has one
//                     tie, f = 0.5, which both round to 128): the two differ only on HDR-mode partitions.
// Void-extent colours are 16-bit values too and go through the same last step.
#pragma once

#include <cstdint>

#include "util/name_table.h"

namespace pvtc::astc {

enum class Model : uint8_t { Astcenc, DecodeModeUnorm8, Float16 };

inline constexpr NameEntry<Model> kModelNames[] = {
    {Model::Astcenc, "astcenc"}, {Model::DecodeModeUnorm8, "decode-unorm8"}, {Model::Float16, "float16"}};

// The 8-bit value model `m` makes of the 16-bit interpolation result `c`.
uint8_t to_unorm8(uint16_t c, Model m);

// The FP16 value (as its 16 bits) the specification's decode_float16 makes of `c`.
uint16_t to_float16_bits(uint16_t c);

}  // namespace pvtc::astc
