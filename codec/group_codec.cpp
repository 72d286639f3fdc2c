#include "codec/group_codec.h"

#include <stdexcept>
#include <string>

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
}  // namespace

std::vector<uint8_t> encode_group(const EncodeOptions& opt, Extent3 extent,
                                  std::span<const std::span<const uint8_t>> steps) {
  check_steps(opt.format, extent, steps);
  switch (opt.format) {
    case Format::Raw: return {steps[0].begin(), steps[0].end()};
    case Format::PVTC:
    case Format::EPVTC: break;
  }
  throw std::invalid_argument(std::string("encoding ") + std::string(to_string(opt.format)) + " is not built yet");
}

std::vector<std::vector<uint8_t>> decode_group(Format format, Extent3 extent, std::span<const uint8_t> payload,
                                               const DecodeOptions& opt) {
  auto expected = group_bytes(format, extent);
  if (!expected || payload.size() != *expected)
    throw std::invalid_argument("a " + std::string(to_string(format)) + " group of extent " + extent.to_string() +
                                " needs " + (expected ? std::to_string(*expected) : std::string("too many")) +
                                " bytes, got " + std::to_string(payload.size()));
  switch (format) {
    case Format::Raw: return {std::vector<uint8_t>(payload.begin(), payload.end())};
    case Format::PVTC:
    case Format::EPVTC: break;
  }
  throw std::invalid_argument(std::string("decoding ") + std::string(to_string(format)) + " is not built yet");
}

}  // namespace pvtc
