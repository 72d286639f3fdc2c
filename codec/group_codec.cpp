#include "codec/group_codec.h"

#include <stdexcept>
#include <string>

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "codec/block_decode.h"
#include "codec/block_encode.h"
#include "codec/ccc.h"

namespace pvtc {

std::optional<Quality> parse_quality(std::string_view name) {
  if (name == "fast") return Quality::Fast;
  if (name == "high") return Quality::High;
  if (name == "max") return Quality::Max;
  return std::nullopt;
}

std::string_view to_string(Quality q) {
  switch (q) {
    case Quality::Fast: return "fast";
    case Quality::High: return "high";
    case Quality::Max: return "max";
  }
  return "unknown";
}

namespace {
void check_steps(Format f, Extent3 extent, std::span<const std::span<const uint8_t>> steps) {
  if (steps.size() != format_info(f).steps_per_group)
    throw std::invalid_argument(std::string(to_string(f)) + " groups hold " +
                                std::to_string(format_info(f).steps_per_group) + " steps, got " +
                                std::to_string(steps.size()));
  for (auto s : steps)
    if (s.size() != extent.voxels())
      throw std::invalid_argument("a step of " + std::to_string(s.size()) + " voxels for extent " +
                                  extent.to_string());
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
  switch (opt.format) {
    case Format::Raw: return {steps[0].begin(), steps[0].end()};
    case Format::PVTC:
    case Format::EPVTC: return encode_blocks(opt, extent, steps);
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
                       std::span<const std::span<uint8_t>> out) {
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
  const uint32_t bx = blocks_x(format, extent), by = blocks_y(format, extent);
  const size_t bb = format_info(format).block_bytes;
  const bool bc2 = format == Format::EPVTC;
  const bool correct = bc2 && opt.apply_ccc;
  uint8_t* const o0 = out[0].data();
  uint8_t* const o1 = out[1].data();
  uint8_t* const o2 = out[2].data();
  tbb::parallel_for(uint32_t(0), extent.z, [&](uint32_t z) {
    Rgba8 t[16];
    for (uint32_t j = 0; j < by; ++j) {
      const uint32_t rows = std::min(4u, extent.y - 4 * j);
      for (uint32_t i = 0; i < bx; ++i) {
        const uint8_t* b = payload.data() + ((uint64_t(z) * by + j) * bx + i) * bb;
        bc2 ? decode_bc2_block(b, opt.profile, t) : decode_bc1_block(b, opt.profile, t);
        const uint32_t cols = std::min(4u, extent.x - 4 * i);
        for (uint32_t r = 0; r < rows; ++r) {
          const uint64_t v = extent.index(4 * i, 4 * j + r, z);
          for (uint32_t c = 0; c < cols; ++c) {
            const Rgba8& x = t[4 * r + c];
            if (correct) {
              const int k = x.a / 17;
              o0[v + c] = ccc_correct8(opt.ccc, x.r, k);
              o1[v + c] = ccc_correct8(opt.ccc, x.g, k);
              o2[v + c] = ccc_correct8(opt.ccc, x.b, k);
            } else {
              o0[v + c] = x.r, o1[v + c] = x.g, o2[v + c] = x.b;
            }
          }
        }
      }
    }
  });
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
