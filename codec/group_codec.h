// Whole-group encode and decode: the one entry point the container, the player and the CLI use to turn
// steps into a group payload and back, for every format. A group holds format_info(f).steps_per_group
// steps (SPEC §4); payload layout is Layout::Linear for raw and Layout::BlockArray for PVTC/E-PVTC and ASTC.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "codec/decode_kernel.h"
#include "codec/format.h"
#include "codec/profile.h"
#include "codec/quality.h"
#include "codec/volume.h"

namespace pvtc {

struct EncodeOptions {
  Format format = Format::PVTC;
  Quality quality = Quality::High;
  DecodeProfile profile = DecodeProfile::Ideal;  // the decoder the encoder optimises for
  CccFormula ccc = CccFormula::Exact;            // E-PVTC only
  bool even_precision = false;                   // PVTC/E-PVTC: even out the R/G/B precision (SPEC §4)
};

struct DecodeOptions {
  DecodeProfile profile = DecodeProfile::Ideal;
  CccFormula ccc = CccFormula::Exact;
  bool apply_ccc = true;  // E-PVTC: return corrected values (false: the plain colour channels)
};

// `steps` holds exactly steps_per_group volumes of extent.voxels() bytes (the caller repeats the last
// real step for padding; see group_step()). Deterministic: the same bytes for any thread count.
std::vector<uint8_t> encode_group(const EncodeOptions& opt, Extent3 extent,
                                  std::span<const std::span<const uint8_t>> steps);

// Decodes a payload of group_bytes(format, extent) bytes into steps_per_group volumes of
// extent.voxels() bytes (padding texels dropped). Throws std::invalid_argument on a size mismatch.
std::vector<std::vector<uint8_t>> decode_group(Format format, Extent3 extent, std::span<const uint8_t> payload,
                                               const DecodeOptions& opt);

// The same into caller-owned buffers: `out` holds steps_per_group spans of extent.voxels() bytes each
// (no allocation; the player's and the benchmark's path). Parallel over block rows (TBB), with the
// fastest kernel this CPU runs.
void decode_group_into(Format format, Extent3 extent, std::span<const uint8_t> payload, const DecodeOptions& opt,
                       std::span<const std::span<uint8_t>> out);
// The same with a chosen implementation (codec/decode_kernel.h; tests and benchmarks): every kernel gives
// the same bytes. Throws std::invalid_argument for a kernel this CPU cannot run.
void decode_group_into(Format format, Extent3 extent, std::span<const uint8_t> payload, const DecodeOptions& opt,
                       std::span<const std::span<uint8_t>> out, DecodeKernel kernel);

}  // namespace pvtc
