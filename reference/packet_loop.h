// The reference renderer's packet loop (docs/reference.md, "The packet loop"): the fixed8 pipeline for eight
// pixels of one image row at a time, slice by slice in lock step, in SIMD lanes — the same arithmetic as
// the scalar loop of renderer.cpp, which stays the model (renderer_test.cpp holds the two equal, byte for
// byte and sample for sample). Each lane keeps its own pixel's slice range and empty-space jumps, so every
// lane computes exactly the samples the scalar loop computes for that pixel; a lane with nothing to do at a
// slice blends a transparent source, which leaves its destination unchanged (blend.h: M(d, 255) = d).
// Internal to reference/: the kernels are compiled twice (packet_loop_sse2.cpp, packet_loop_avx2.cpp).
#pragma once

#include <cstdint>

#include "codec/format.h"

namespace pvtc::reference {

inline constexpr uint32_t kPacketLanes = 8;

// What every packet of a frame shares.
struct PacketFrame {
  // Per slice k, v at fx = fy = 0 along each axis (SliceGeometry::slices' bases, split by axis).
  const float* base[3] = {};
  float du[3] = {}, dv[3] = {};
  // The texels (FrameTexels), `bytes` of them in all, at least 4 and below 2^31; a texel is `channels` bytes.
  const uint8_t* texels = nullptr;
  int32_t bytes = 0, row_stride = 0, layer_stride = 0;
  int32_t size[3] = {};        // the texture's size
  float tap_scale[3] = {};     // fp32(size · 256) per axis (ShaderSampler)
  float st_scale[2] = {1, 1};  // PVTC / E-PVTC: fp32(true / padded) along x and y
  // The source colour of each filtered value, RGBA8 in a word, premultiplied, from the transfer lookup:
  // index c (raw, PVTC) or c · 256 + a (E-PVTC: the corrected channel's and the CCC alpha's 8-bit mixes).
  const uint32_t* source = nullptr;
  // Empty-space skipping: the finest level's table (one byte per brick, 1: empty, with 3 bytes of padding),
  // nullptr when the frame does not skip; and what the renderer does for a sample whose first taps are in
  // an empty brick: the last slice it may jump to (renderer.cpp empty_jump), counting the jump.
  const uint8_t* empty = nullptr;
  uint32_t empty_nx = 0, empty_ny = 0, empty_shift = 0;
  uint32_t (*jump)(void* context, uint32_t lane, uint32_t k, int32_t i, int32_t j, int32_t l) = nullptr;
};

// One packet: lanes px .. px + 7 of row py; lane l draws slices [first[l], last[l]) (first >= last: none, as
// for lanes past the image's edge) and writes its pixel to out + 4l if l < lanes.
struct Packet {
  uint32_t px = 0, py = 0, lanes = 0;
  uint32_t first[kPacketLanes] = {}, last[kPacketLanes] = {};
  uint8_t* out = nullptr;
  void* jump_context = nullptr;
  uint64_t tested = 0, filtered = 0;  // added to
};

// The kernels; `format` picks the fetch. The AVX2 one only where the CPU has AVX2 (util/cpu.h).
void render_packet_sse2(Format format, const PacketFrame& frame, Packet& packet);
void render_packet_avx2(Format format, const PacketFrame& frame, Packet& packet);

}  // namespace pvtc::reference
