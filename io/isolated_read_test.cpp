// The format libraries' parses in a child process (io/isolated_read.h): the same results and errors as
// in-process, and a library that aborts or asks for whatever a header claims ends in a FileError instead
// of the process.
#include "io/isolated_read.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "io/load.h"
#include "io/samples.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"
#include "util/isolated.h"

using namespace pvtc;
using namespace pvtc::io;
using Catch::Matchers::Contains;

namespace {

// Runs f with isolation off, then restores it.
template <typename F>
auto in_process(F&& f) {
  set_isolation(false);
  try {
    auto r = f();
    set_isolation(true);
    return r;
  } catch (...) {
    set_isolation(true);
    throw;
  }
}

void truncate_file(const std::filesystem::path& p, size_t bytes) { std::filesystem::resize_file(p, bytes); }

}  // namespace

TEST_CASE("an isolated read returns what the in-process read returns, with its progress", "[isolated]") {
  pvtc::test::TempDir dir;
  samples::dicom_series(dir / "heart", 3, 4, true);
  samples::netcdf_ocean(dir / "ocean.nc", false);
  for (const auto& input : {dir / "heart", dir / "ocean.nc"}) {
    LoadOptions opt;
    std::vector<std::string> progress;
    opt.progress = [&](std::string_view what, uint64_t done, uint64_t total) {
      progress.push_back(std::string(what) + " " + std::to_string(done) + "/" + std::to_string(total));
    };
    REQUIRE(isolation_enabled());
    const FloatAnimation isolated = load_float(input, opt);
    const std::vector<std::string> isolated_progress = progress;
    progress.clear();
    const FloatAnimation direct = in_process([&] { return load_float(input, opt); });
    CHECK(isolated.extent == direct.extent);
    CHECK(isolated.spacing == direct.spacing);
    CHECK(isolated.source_type == direct.source_type);
    CHECK(isolated.steps == direct.steps);
    CHECK(isolated_progress == progress);
    CHECK(list_input(input) == in_process([&] { return list_input(input); }));
  }
}

TEST_CASE("an isolated read's errors keep their kind and text", "[isolated]") {
  pvtc::test::TempDir dir;
  samples::hdf5_fields(dir / "fields.h5");
  LoadOptions opt;
  opt.variable = "/nonesuch";
  std::string direct;
  try {
    in_process([&] { return load_float(dir / "fields.h5", opt); });
  } catch (const UsageError& e) {
    direct = e.what();
  }
  REQUIRE_FALSE(direct.empty());
  CHECK_THROWS_MATCHES(load_float(dir / "fields.h5", opt), UsageError, Catch::Matchers::Message(direct));

  samples::netcdf_ocean(dir / "cut.nc", false);
  truncate_file(dir / "cut.nc", std::filesystem::file_size(dir / "cut.nc") / 2);
  std::string file_problem;
  try {
    in_process([&] { return load_float(dir / "cut.nc"); });
  } catch (const FileError& e) {
    file_problem = e.what();
    CHECK(e.file() == dir / "cut.nc");
  }
  REQUIRE_FALSE(file_problem.empty());
  try {
    load_float(dir / "cut.nc");
    FAIL("no error");
  } catch (const FileError& e) {
    CHECK(std::string(e.what()) == file_problem);
    CHECK(e.file() == dir / "cut.nc");
  }
}

TEST_CASE("a DICOM file on which GDCM aborts is a FileError naming the library and its assertion", "[isolated]") {
  // GDCM 3.0 (Debian builds it with assertions) aborts in its meta-header reader on this slice cut at 160
  // bytes (found by tests/mutation/importer_mutants.py); an abort would end the program, or a Python session.
  pvtc::test::TempDir dir;
  samples::dicom_series(dir / "heart", 1, 3, false);
  const auto slice = *std::filesystem::directory_iterator(dir / "heart");
  truncate_file(slice.path(), 160);
  for (const auto& input : {slice.path(), dir / "heart"}) {
    CHECK_THROWS_MATCHES(load_animation(input), FileError,
                         Catch::Matchers::Predicate<FileError>(
                             [](const FileError& e) {
                               const std::string s = e.what();
                               return s.find("the DICOM library (GDCM) stopped on this file: SIGABRT") !=
                                          std::string::npos &&
                                      s.find("Assertion") != std::string::npos;
                             },
                             "names GDCM, SIGABRT and its assertion"));
    CHECK_THROWS_WITH(list_input(input), Contains("the DICOM library (GDCM) stopped on this file: SIGABRT"));
  }
}

TEST_CASE("a library's memory is bounded by the input's size and what its header validly needs", "[isolated]") {
  pvtc::test::TempDir dir;
  samples::dicom_multiframe(dir / "frames.dcm", 6);
  const LibraryCall call{"DICOM", "GDCM", dir / "frames.dcm", {dir / "frames.dcm"}, 0};
  CHECK(library_memory(call) ==
        kLibraryMemoryBase + kLibraryMemoryPerByte * std::filesystem::file_size(dir / "frames.dcm"));
  LibraryCall set = call;
  set.memory = 5 << 20;
  CHECK(library_memory(set) == uint64_t(5) << 20);
  // A reader that allocates beyond its limit gets a clear error, not the machine's memory.
  CHECK_THROWS_WITH(read_isolated(set, {},
                                  [](const Progress&) -> Loaded {
                                    std::vector<char> v(uint64_t(1) << 30);
                                    volatile char last = v.back();  // the allocation is used
                                    (void)last;
                                    return {};
                                  }),
#if defined(__SANITIZE_ADDRESS__)
                    // AddressSanitizer's allocator ends the child where malloc would return null.
                    Contains("frames.dcm: the DICOM library (GDCM) stopped on this file"));
#else
                    Contains("frames.dcm: the DICOM library (GDCM) needed more memory than the 5 MiB"));
#endif
  // The file itself still reads within the default limit (its pixels are validated, then expected).
  CHECK(load_float(dir / "frames.dcm").step_count() == 1);
}
