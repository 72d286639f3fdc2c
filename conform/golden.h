// Golden reference images (docs/conformance.md, "Golden sets"): the reference's frames of a suite's frame
// cases, stored as PNGs with the suite beside them, so a later build can check that its reference still
// renders the same bytes without a driver (a regression test of the reference itself).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "conform/suite.h"
#include "util/progress.h"

namespace pvtc::conform {

// Writes DIR/suite.json (the suite's text), DIR/CASE-stepT.png per rendered step of every frame case
// matching `filter`, and DIR/manifest.json listing them; the set as a whole, atomically (util/atomic_file.h
// AtomicDirectory): an earlier set in DIR is replaced only once the new one is complete. FileError for a DIR
// that is neither empty nor a set. Returns the images written (0: nothing written).
size_t generate_golden(const std::filesystem::path& suite_file, const std::filesystem::path& dir,
                       const std::string& filter, const Progress& progress = {});

struct GoldenMismatch {
  std::string file;     // the PNG
  std::string problem;  // "N pixels differ, max M LSB" or what is wrong with the file
};

// Re-renders every image DIR/manifest.json lists (from DIR/suite.json) and compares it with the stored PNG.
// Throws FileError for a missing or malformed manifest or suite.
std::vector<GoldenMismatch> check_golden(const std::filesystem::path& dir, size_t* checked = nullptr,
                                         const Progress& progress = {});

}  // namespace pvtc::conform
