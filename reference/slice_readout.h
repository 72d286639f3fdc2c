// What the GL slice shader computed for one slice at one pixel (gpu::SliceRenderer::readout, docs/gpu.md
// "Readouts"), as plain values: the conformance runner and the reducer set them against the reference's own
// arithmetic (conform/attribution.h) without a GL context, so the struct lives here, beside the models.
#pragma once

#include <array>
#include <cstdint>

namespace pvtc::reference {

// What the slice shader computed for one slice at one pixel (gpu::SliceRenderer::readout), each value as the
// bits the shader holds; all bits set where the slice ran no fragment (or discarded it before the value).
enum ReadoutValue : int {
  kReadVx = 0,
  kReadVy,
  kReadVz,      // the volume coordinate (fp32 bits)
  kReadInside,  // 1 once the sample passed the inside test
  kReadTx,
  kReadTy,
  kReadTz,            // the texture coordinate: raw v; PVTC / E-PVTC st.x, st.y and zs = v.z·Z·256
  kReadLayer,         // PVTC / E-PVTC: i0 | i1 << 11 | w << 22 (the layers and the 8-bit weight)
  kReadFiltered,      // PVTC / E-PVTC: to8 of layer i0's and i1's filtered channel, then alpha
  kReadValue,         // what the transfer function is looked up at (fp32 bits)
  kReadInterpolated,  // PVTC / E-PVTC: the channel after the layer interpolation, before the CCC
  kReadoutValues
};
constexpr uint32_t kNoFragment = 0xFFFFFFFFu;

struct SliceReadout {
  std::array<uint32_t, kReadoutValues> bits{};
  std::array<uint8_t, 4> tf{};  // the transfer-function colour, as the output conversion writes it
  bool drawn() const { return bits[kReadVx] != kNoFragment; }
  bool inside() const { return bits[kReadInside] == 1; }
};

}  // namespace pvtc::reference
