// What every fuzz target shares: a scratch directory for the files it hands to the readers (they take
// paths, as the tool does), and the rule for what counts as a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "util/error.h"

namespace pvtc::fuzz {

// A directory of this process's own (parallel fuzzing jobs must not share files), removed at exit.
const std::filesystem::path& scratch_dir();

// Writes the bytes to scratch_dir()/name, replacing any earlier file, and returns its path.
std::filesystem::path write_scratch(std::string_view name, const uint8_t* data, size_t size);

// Whether content detection (io/detect.cpp) hands these bytes to one of the readers built on another
// library with a fuzz target of its own (NetCDF, HDF5, OpenVDB, DICOM: netcdf_fuzz, hdf5_fuzz, vdb_fuzz,
// dicom_fuzz). The targets that go through the whole load path for their own format (nifti, nrrd) skip such
// inputs: those libraries' own bugs, found by their targets (docs/fuzzing.md), are not findings of these.
bool for_another_library(const uint8_t* data, size_t size);

// Runs f. The errors pvtc reports for bad input are the expected outcome of most inputs; anything else
// (another exception type, a crash, a sanitizer report) escapes to libFuzzer and is a finding.
template <typename F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const FileError&) {
  } catch (const UsageError&) {
  } catch (const UnsupportedError&) {
  }
}

}  // namespace pvtc::fuzz
