// The stages of the pipeline a frame goes through, in the order a frame difference is attributed (SPEC §7,
// docs/conformance.md): the one definition of their names, used by the probes (gpu/probe.h), the stage
// models of a driver row (driver_model.h), the conformance runner's first differing stage and the reports.
// Output comes first because every probe reads its result through it: a broken conversion to RGBA8 makes
// every later check differ, so it is the stage to blame before any other.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace pvtc::reference {

enum class Stage : uint8_t {
  None = 0,     // no stage differs
  Setup,        // the case did not run (an error before any frame)
  Output,       // fragment colour to RGBA8
  Fp32,         // shader arithmetic (fused or not): the coordinates' precondition
  Decode,       // S3TC block decode (and the frame's uploaded blocks)
  Coordinates,  // the volume and texture coordinates of a sample
  Filter,       // bilinear within a layer / trilinear in 3D
  Layer,        // layer selection and interpolation between layers
  Ccc,          // E-PVTC's correction
  Transfer,     // the transfer-function lookup
  Blend,        // blending one slice onto the framebuffer
  Composite,    // the slices together: order and count (each stage alone matches)
};

struct StageInfo {
  Stage stage;
  std::string_view name;
};

inline constexpr std::array<StageInfo, 12> kStages{{
    {Stage::None, "none"},
    {Stage::Setup, "setup"},
    {Stage::Output, "output"},
    {Stage::Fp32, "fp32"},
    {Stage::Decode, "decode"},
    {Stage::Coordinates, "coordinates"},
    {Stage::Filter, "filter"},
    {Stage::Layer, "layer"},
    {Stage::Ccc, "ccc"},
    {Stage::Transfer, "transfer"},
    {Stage::Blend, "blend"},
    {Stage::Composite, "composite"},
}};

constexpr bool stages_in_enum_order() {
  for (size_t i = 0; i < kStages.size(); ++i)
    if (size_t(kStages[i].stage) != i) return false;
  return true;
}
static_assert(stages_in_enum_order(), "kStages rows must be in enum order");

constexpr std::string_view to_string(Stage s) { return kStages[size_t(s)].name; }

constexpr std::optional<Stage> parse_stage(std::string_view name) {
  for (const StageInfo& s : kStages)
    if (s.name == name) return s.stage;
  return std::nullopt;
}

}  // namespace pvtc::reference
