// Expected failures, the way Mesa CI keeps its fails lists (docs/conformance.md, "Expectations"): a text file
// that names the cases a driver is known to fail and how, so that a run tells "known defect, still there"
// from "new failure" and from "fixed". One line per case name or glob, `#` starts a comment:
//
//   # softpipe, Mesa 22.3.6 (Debian 12), measured 2026-12-23
//   probe-trilinear      known-defect softpipe-3d-stale-tile
//   frame-real-raw/*     known-defect softpipe-3d-stale-tile
//   frame-foo            failed
//
// A case the list does not name must pass (bit-exact or within bounds). A line that matches no case of a run
// is not an error there (another shard, filter or suite holds its cases).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "conform/runner.h"
#include "reference/driver_defect.h"

namespace pvtc::conform {

struct ExpectedFailure {
  std::string pattern;           // a case name or a glob (suite.h matches)
  bool known_defect = false;     // else: failed
  reference::DefectSet defects;  // known_defect: the defects it names
  uint32_t line = 0;
  std::string to_string() const;  // "known-defect softpipe-3d-stale-tile" or "failed"
};

struct FailsList {
  std::filesystem::path source;
  std::vector<ExpectedFailure> entries;
  // The first entry whose pattern matches `case_name`, or nullptr.
  const ExpectedFailure* find(std::string_view case_name) const;
};

// FileError naming the file and the line for a malformed line or an unknown defect.
FailsList parse_fails_list(std::string_view text, const std::filesystem::path& source);
FailsList load_fails_list(const std::filesystem::path& path);

// Whether a case's result is what `e` expects (nullptr: the case must pass).
bool meets(const CaseResult& c, const ExpectedFailure* e);

// Sets every case's outcome and `expected` (what the list says of it) and r.fails_list.
void apply_fails_list(SuiteResult& r, const FailsList& list);

}  // namespace pvtc::conform
