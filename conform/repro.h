// The folder pvtc reduce writes for a bug report (docs/reduce.md): the reduced case's data (NRRD of its 8-bit
// voxels, and the container the case encodes), a suite file that runs it again through pvtc conform, the two
// pvtc render commands that draw it on the driver and with the reference, the differing pixels' expected and
// actual values, and — where a plain GL program can show the finding (a filter-stage finding on a 3D texture)
// — repro.c with its Makefile: EGL and OpenGL only, no project code, which samples the reduced texture at the
// differing fetches, prints the values and exits 1 on FAIL, 0 on PASS. A README says what it all shows.
#pragma once

#include <filesystem>
#include <string>

#include "conform/reduce.h"

namespace pvtc::conform {

struct ReproContext {
  std::string suite, case_name;  // where the case came from (README, suite file)
  std::string driver_option;     // the --driver word of the renders (llvmpipe, softpipe, auto)
  std::string driver;            // the driver's description (Backend::description)
};

// Writes the folder `dir` (created; files replaced one by one, each atomically). Returns the names of the
// files written. FileError when it cannot.
std::vector<std::string> write_reproducer(const std::filesystem::path& dir, const ReduceResult& r,
                                          const ReproContext& ctx);

// repro.c alone (empty when the finding has no sample reproducer).
std::string repro_c(const ReduceResult& r, const ReproContext& ctx);

}  // namespace pvtc::conform
