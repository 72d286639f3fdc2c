// Conformance suites (docs/conformance.md): JSON files under data/suites/ listing cases. A *probe* case runs
// one driver probe (gpu/probe.h); a *frame* case generates a data set, encodes it, renders steps with the
// reference and with the driver, and compares the frames. Fields a case leaves out come from the suite's
// "defaults" object, then from the initialisers below.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "codec/format.h"
#include "codec/profile.h"
#include "codec/quality.h"
#include "codec/volume.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"

namespace pvtc::conform {

// What a frame case asks of the driver: the same bytes as the reference (the reference models this
// driver), or only a result within the bounds of every stage that differs (an unmodelled driver).
enum class Expectation : uint8_t { Exact = 0, Bounds = 1 };

struct FrameCase {
  std::string dataset = "vortex";  // data/generators/datasets.h
  Extent3 size{24, 20, 8};
  uint32_t steps = 3;  // generated
  uint64_t seed = 1;
  // Instead of a data set: a file of 8-bit voxels (an NRRD of codes as pvtc generate or pvtc reduce write it,
  // a raw container, anything io::load_animation reads), named relative to the suite file; it sets the size
  // and the steps. `animation`: voxels held in memory (pvtc reduce), never written to a suite.
  std::string data;
  std::shared_ptr<const Animation> animation;
  std::vector<uint32_t> render_steps{0, 1, 2};
  Format format = Format::PVTC;
  Quality quality = Quality::Fast;
  DecodeProfile encode_profile = DecodeProfile::Llvmpipe;
  // The decoder the reference models; unset: the driver model's (RunOptions::reference_model).
  std::optional<DecodeProfile> reference_profile;
  CccFormula ccc = CccFormula::Exact;
  std::array<double, 3> rotate{20, 35, 10};
  double scale = 1.0;
  uint32_t slices = 0;  // 0: the volume's diagonal
  uint32_t width = 48, height = 40;
  // Only this rectangle of the viewport: x, y (rows from the top), width, height; width 0: all of it.
  std::array<uint32_t, 4> region{0, 0, 0, 0};
  uint32_t drawn_width() const { return region[2] ? region[2] : width; }  // what the frames hold
  uint32_t drawn_height() const { return region[2] ? region[3] : height; }
  uint32_t slice_count() const { return slices ? slices : reference::default_slice_count(size); }
  std::string tf = std::string(reference::kDefaultTransferFunction);
  reference::FramebufferFormat framebuffer = reference::FramebufferFormat::RGBA8;
  reference::LayerInterpolation layers = reference::LayerInterpolation::Fixed8;
  Expectation expect = Expectation::Exact;
  double tolerance_lsb = 2;  // Bounds: largest per-channel frame difference accepted
};

struct ProbeCaseSpec {
  std::string probe;  // gpu/probe.h name
  uint32_t samples = 4096;
  uint64_t seed = 1;
};

struct Case {
  enum class Kind : uint8_t { Probe, Frame } kind = Kind::Frame;
  std::string name;  // unique in the suite
  std::string description;
  ProbeCaseSpec probe;
  FrameCase frame;
  // The driver models (reference/driver_model.h) under which the case runs; empty: every one. A case left
  // out under the reference's model is skipped and listed as such (e.g. softpipe frames larger than its
  // float tiles allow, which the reference cannot draw under that model).
  std::vector<std::string> models;
};

// A combination of a matrix that the suite names as not run, with the reason ("exclude" in a matrix).
struct ExcludedCase {
  std::string name;
  std::string reason;
};

struct Suite {
  std::string name;
  std::string description;
  std::filesystem::path source;
  std::vector<Case> cases;  // the "cases" in order, then each matrix's expansion
  std::vector<ExcludedCase> excluded;
};

// Parses a suite; `source` names it in errors (FileError naming the case and the field at fault).
Suite parse_suite(std::string_view json_text, const std::filesystem::path& source);
Suite load_suite(const std::filesystem::path& path);
// A suite name (a file NAME.json in `suite_dir`) or a path to a JSON file.
Suite resolve_suite(const std::string& name_or_path, const std::filesystem::path& suite_dir);
// The directory of the built-in suites: $PVTC_SUITE_DIR, else the source tree's data/suites, else the
// installed copy, PREFIX/share/pvtc/suites beside PREFIX/bin/pvtc.
std::filesystem::path default_suite_dir();

// Cases whose name matches a glob `pattern` ('*' any run, '?' one character; empty: all).
bool matches(std::string_view pattern, std::string_view name);

std::string_view to_string(Expectation e);

// Whether case `c` runs under the driver model named `model` (its "models" list, empty: any).
bool runs_under(const Case& c, std::string_view model);

// Part K of N of a suite, for a farm: a case is in shard K when hash(name) mod N = K − 1 (FNV-1a-64, Murmur3's
// finaliser). It depends on
// the name and N alone, so every case is in exactly one shard, whatever the order of the cases, the other
// cases and the filter (a shard of a filtered suite is the filter of the shard).
struct Shard {
  uint32_t index = 1, count = 1;  // 1 <= index <= count
  std::string to_string() const;  // "K/N"
};
// "K/N" with 1 <= K <= N; UsageError otherwise.
Shard parse_shard(std::string_view text);
bool in_shard(const Shard& shard, std::string_view case_name);

}  // namespace pvtc::conform
