// pvtc reduce (docs/reduce.md): a frame case that fails, or shows a known defect, shrunk to a minimal case
// that still does so at the same stage, for a bug report. The reduction is greedy and deterministic: it
// tries, in a fixed order, fewer steps, a smaller volume (each axis, then the voxels' contents), a simpler
// view, fewer slices and a smaller viewport, and keeps a step only when the case's symptom (verdict, first
// differing stage, defects) stays the original's. Each try is a real run on the driver against the
// reference (run_frame). Then it gathers what a bug report quotes: every differing pixel's expected and
// actual value and, for a filter-stage finding on a 3D texture, the texture fetches whose results differ
// (repro.h writes them into a standalone program).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "conform/runner.h"
#include "reference/driver_defect.h"
#include "reference/stage.h"
#include "util/progress.h"

namespace pvtc::conform {

// What a case shows: the part that must stay the same while it shrinks.
struct Symptom {
  CaseVerdict verdict = CaseVerdict::BitExact;
  reference::Stage stage = reference::Stage::None;
  reference::DefectSet defects;
  bool operator==(const Symptom&) const = default;
  bool passes() const { return plain_outcome(verdict) == Outcome::Pass; }
  std::string to_string() const;  // "known-defect softpipe-3d-stale-tile at filter", "failed at decode"
};
Symptom symptom_of(const CaseResult& r);

// One differing pixel of the reduced frame (image coordinates, row 0 at the top): what the reference draws
// (for a known defect: without it, what the driver should have drawn) and what the driver draws.
struct PixelValues {
  uint32_t x = 0, y = 0;
  std::array<uint8_t, 4> expected{}, actual{};
};

// One texture fetch of the reduced frame whose result differs (a filter-stage finding on a 3D texture):
// the coordinate the shader handed textureLod, its eight taps, and the results as 8-bit values after the
// output conversion, the driver's against the model's without defects and the D3D11-minimum bounds.
struct FetchValues {
  uint32_t x = 0, y = 0, slice = 0;  // the pixel (row 0 at the top) and slice that sampled it
  std::array<float, 3> coordinate{};
  std::array<std::array<int32_t, 3>, 8> taps{};
  uint8_t actual = 0, expected = 0, low = 0, high = 255;
  bool outside_bounds() const { return actual < low || actual > high; }
};

struct ReduceOptions {
  uint32_t max_runs = 600;  // runs on the driver (each renders the case once), the original's included
  Progress progress;        // "reduce", runs done of max_runs
  std::function<void(const std::string&)> log;  // one line per step kept
};

enum class ReduceStatus : uint8_t {
  Reduced,           // the case shows its symptom, reduced as far as the steps go
  Passes,            // the case is bit-exact or within bounds: nothing to reduce
  NotDeterministic,  // two runs of the original drew different frames: nothing reduced
};

struct ReduceResult {
  ReduceStatus status = ReduceStatus::Reduced;
  std::string message;
  Symptom symptom;
  reference::DriverModel model = reference::kDriverModels[0];  // the row judged under, with its defects
  FrameCase original, reduced;  // reduced: the voxels in reduced.animation, one rendered step
  CaseResult result;            // the reduced case's run
  std::vector<PixelValues> pixels;
  std::vector<FetchValues> fetches;
  std::vector<std::string> steps;  // the steps kept, in order
  uint32_t runs = 0;
  double seconds = 0;
};

// Reduces frame case `c` on `driver` under `model` (the row with the defects the probes found).
ReduceResult reduce_case(const FrameCase& c, Backend& driver, const reference::DriverModel& model,
                         const ReduceOptions& opt = {});

}  // namespace pvtc::conform
