// The implementations of the BC1/BC2 group decoders (docs/codec.md, "Fast decoding"). They all produce the
// same bytes: Plain is the model (one block at a time through decode_bc1_block/decode_bc2_block, then
// the CCC per texel), the others are held to it by codec/fast_decode_test.cpp over every profile.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace pvtc {

enum class DecodeKernel : uint8_t {
  Best = 0,   // the fastest kernel this CPU runs (chosen once at run time)
  Plain = 1,  // the model: per-block decode into texels, then copy out
  Table = 2,  // portable: palette once per block from packed per-profile tables, indices by shifts
  Sse2 = 3,   // x86-64 baseline: four blocks a row, 16-byte selects (the Table kernel at the edges)
  Avx2 = 4,   // AVX2 where the CPU has it: four blocks a row, byte shuffles as table lookups
};

std::string_view to_string(DecodeKernel k);
std::optional<DecodeKernel> parse_decode_kernel(std::string_view name);
// Whether this build and CPU can run k (Best, Plain and Table always can).
bool kernel_available(DecodeKernel k);
// Best resolved to a concrete kernel; any other kernel unchanged.
DecodeKernel resolve_kernel(DecodeKernel k);
// Every concrete kernel this build and CPU can run, Plain first.
std::span<const DecodeKernel> available_kernels();

}  // namespace pvtc
