#include "codec/group_codec.h"

#include <stdexcept>
#include <string>

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "codec/astc_encode.h"
#include "codec/astc_group_decode.h"
#include "codec/block_decode.h"
#include "codec/block_encode.h"
#include "codec/ccc.h"
#include "codec/fast_decode.h"

namespace pvtc {

std::optional<Quality> parse_quality(std::string_view name) { return value_in(kQualityNames, name); }

std::string_view to_string(Quality q) { return name_in(kQualityNames, q, "unknown"); }

namespace {
void check_steps(Format f, Extent3 extent, std::span<const std::span<const uint8_t>> steps) {
  if (steps.size() != format_info(f).steps_per_group)
    throw std::invalid_argument(std::string(to_string(f)) + " groups hold " +
                                std::to_string(format_info(f).steps_per_group) + " steps, got " +
                                std::to_string(steps.size()));
  for (auto s : steps)
    if (s.size() != extent.voxels())
      throw std::invalid_argument("a step of " + std::to_string(s.size()) + " voxels for extent " + extent.to_string());
}

// Every block of the group, each written at its fixed offset: the same bytes for any thread count.
std::vector<uint8_t> encode_blocks(const EncodeOptions& opt, Extent3 extent,
                                   std::span<const std::span<const uint8_t>> steps) {
  const uint32_t bx = blocks_x(opt.format, extent), by = blocks_y(opt.format, extent);
  const size_t bb = format_info(opt.format).block_bytes;
  std::vector<uint8_t> out(*group_bytes(opt.format, extent));
  if (extent.voxels() == 0) return out;
  BlockEncodeParams p;
  p.profile = opt.profile;
  p.quality = opt.quality;
  p.ccc = opt.ccc;
  p.even_precision = opt.even_precision;
  const uint64_t blocks = uint64_t(bx) * by * extent.z;
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, blocks, 16), [&](const tbb::blocked_range<uint64_t>& r) {
    BlockTexels t;
    for (uint64_t b = r.begin(); b != r.end(); ++b) {
      const uint32_t i = uint32_t(b % bx), j = uint32_t(b / bx % by), z = uint32_t(b / (uint64_t(bx) * by));
      for (uint32_t row = 0; row < 4; ++row)
        for (uint32_t col = 0; col < 4; ++col) {
          // padding replicates the last row and column (SPEC §4)
          const uint64_t v = extent.index(std::min(4 * i + col, extent.x - 1), std::min(4 * j + row, extent.y - 1), z);
          for (int c = 0; c < 3; ++c) t[4 * row + col][c] = steps[c][v];
        }
      uint8_t* dst = out.data() + b * bb;
      opt.format == Format::PVTC ? encode_pvtc_block(t, p, dst) : encode_epvtc_block(t, p, dst);
    }
  });
  return out;
}
}  // namespace

std::vector<uint8_t> encode_group(const EncodeOptions& opt, Extent3 extent,
                                  std::span<const std::span<const uint8_t>> steps) {
  check_steps(opt.format, extent, steps);
  if (is_astc(opt.format)) return astc::encode_group(opt.format, opt.quality, extent, steps);
  switch (opt.format) {
    case Format::Raw:
      return {steps[0].begin(), steps[0].end()};
    case Format::PVTC:
    case Format::EPVTC:
      return encode_blocks(opt, extent, steps);
    default:
      break;
  }
  throw std::invalid_argument("unknown format code " + std::to_string(int(opt.format)));
}

namespace {
void check_payload(Format format, Extent3 extent, std::span<const uint8_t> payload) {
  auto expected = group_bytes(format, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(format)) + " group of extent " + extent.to_string() +
                                " needs " + (expected ? std::to_string(*expected) : std::string("too many")) +
                                " bytes, got " + std::to_string(payload.size()));
}
}  // namespace

void decode_group_into(Format format, Extent3 extent, std::span<const uint8_t> payload, const DecodeOptions& opt,
                       std::span<const std::span<uint8_t>> out, DecodeKernel kernel) {
  check_payload(format, extent, payload);
  if (out.size() != format_info(format).steps_per_group)
    throw std::invalid_argument("decode_group_into: " + std::to_string(out.size()) + " output steps for a " +
                                std::string(to_string(format)) + " group");
  for (auto s : out)
    if (s.size() != extent.voxels())
      throw std::invalid_argument("decode_group_into: an output step of " + std::to_string(s.size()) +
                                  " voxels for extent " + extent.to_string());
  if (format == Format::Raw) {
    std::copy(payload.begin(), payload.end(), out[0].begin());
    return;
  }
  if (is_astc(format)) {  // one implementation: `kernel` names the BC decoders' (decode_kernel.h)
    astc::decode_group_into(format, extent, payload, profile_info(opt.profile).astc_model, out);
    return;
  }
  const bool correct = format == Format::EPVTC && opt.apply_ccc;
  const CccMode ccc = !correct ? CccMode::None : opt.ccc == CccFormula::Thesis ? CccMode::Thesis : CccMode::Exact;
  const DecodeKernel k = resolve_kernel(kernel);
  if (!kernel_available(k))
    throw std::invalid_argument("decode kernel " + std::string(to_string(k)) + " is not available on this CPU");
  uint8_t* const o[3] = {out[0].data(), out[1].data(), out[2].data()};
  const uint64_t rows = uint64_t(blocks_y(format, extent)) * extent.z;
  // Block rows are independent; a grain of 4 rows (at least 16 texel rows) keeps TBB's overhead small.
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, rows, 4), [&](const tbb::blocked_range<uint64_t>& r) {
    decode_planar_rows(k, format, extent, payload.data(), opt.profile, ccc, o, r.begin(), r.end());
  });
}

void decode_group_into(Format format, Extent3 extent, std::span<const uint8_t> payload, const DecodeOptions& opt,
                       std::span<const std::span<uint8_t>> out) {
  decode_group_into(format, extent, payload, opt, out, DecodeKernel::Best);
}

std::vector<std::vector<uint8_t>> decode_group(Format format, Extent3 extent, std::span<const uint8_t> payload,
                                               const DecodeOptions& opt) {
  check_payload(format, extent, payload);
  std::vector<std::vector<uint8_t>> steps(format_info(format).steps_per_group, std::vector<uint8_t>(extent.voxels()));
  std::vector<std::span<uint8_t>> spans(steps.begin(), steps.end());
  decode_group_into(format, extent, payload, opt, spans);
  return steps;
}

}  // namespace pvtc
