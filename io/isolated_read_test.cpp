// The format libraries' parses in a child process (io/isolated_read.h): the same results and errors as
// in-process, and a library that aborts or asks for whatever a header claims ends in a FileError instead
// of the process.
#include "io/isolated_read.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cerrno>
#include <filesystem>
#include <functional>
#include <span>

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

namespace {

// A reader of one 4x1x1 step whose read() does what `act` says, for the isolated stream's endings.
class ScriptedSteps final : public StepReader {
 public:
  explicit ScriptedSteps(std::function<void()> act) : act_(std::move(act)) {
    layout_.extent = {4, 1, 1};
    layout_.steps = 2;
    layout_.metadata_range = ValueRange{-1, 7, VoxelType::F32};
  }
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return {}; }
  uint64_t read(uint32_t t, uint64_t first, std::span<float> out) override {
    act_();
    for (size_t i = 0; i < out.size(); ++i) out[i] = float(10 * t + first + i) + 0.5f;
    return t;
  }

 private:
  std::function<void()> act_;
  StepLayout layout_;
};

}  // namespace

TEST_CASE("an isolated step reader answers each read from a child, with the layout and values of its reader",
          "[isolated]") {
  pvtc::test::TempDir dir;
  const LibraryCall call{"NetCDF", "netCDF-C", dir / "x.nc", {}, 0};
  auto r = isolated_steps(call, [] { return std::make_unique<ScriptedSteps>([] {}); });
  CHECK(r->layout().extent == Extent3{4, 1, 1});
  CHECK(r->layout().steps == 2);
  CHECK(r->layout().metadata_range == ValueRange{-1, 7, VoxelType::F32});
  std::vector<float> v(3);
  CHECK(r->read(1, 1, v) == 1);
  CHECK(v == std::vector<float>{11.5f, 12.5f, 13.5f});
}

TEST_CASE("an isolated step reader's errors and crashes mid-stream keep their kind and text", "[isolated]") {
  pvtc::test::TempDir dir;
  const LibraryCall call{"NetCDF", "netCDF-C", dir / "x.nc", {}, 5 << 20};
  std::vector<float> v(4);
  // A library that aborts while reading a step (not while opening): the ending, named as for a whole read.
  auto aborts = isolated_steps(call, [] { return std::make_unique<ScriptedSteps>([] { std::abort(); }); });
  CHECK_THROWS_WITH(aborts->read(0, 0, v),
                    Contains("x.nc: the NetCDF library (netCDF-C) stopped on this file: SIGABRT"));
  auto usage = isolated_steps(
      call, [] { return std::make_unique<ScriptedSteps>([] { throw UsageError("x.nc: --var names nothing"); }); });
  CHECK_THROWS_MATCHES(usage->read(1, 0, v), UsageError, Catch::Matchers::Message("x.nc: --var names nothing"));
#if !defined(__SANITIZE_ADDRESS__)
  auto greedy = isolated_steps(call, [] {
    return std::make_unique<ScriptedSteps>([] {
      std::vector<char> big(uint64_t(1) << 30);
      volatile char last = big.back();
      (void)last;
    });
  });
  CHECK_THROWS_WITH(greedy->read(0, 0, v),
                    Contains("x.nc: the NetCDF library (netCDF-C) needed more memory than the 5 MiB"));
#endif

  // A real file damaged after the stream opened: the error of reading the damaged file whole.
  samples::netcdf_ocean(dir / "ocean.nc", false);
  std::unique_ptr<StepReader> r = open_step_reader(dir / "ocean.nc", {});
  REQUIRE(r->streams());
  std::vector<float> step(r->layout().extent.voxels());
  r->read(0, 0, step);
  truncate_file(dir / "ocean.nc", std::filesystem::file_size(dir / "ocean.nc") / 2);
  std::string whole;
  try {
    in_process([&] { return load_float(dir / "ocean.nc"); });
  } catch (const FileError& e) {
    whole = e.what();
  }
  REQUIRE_FALSE(whole.empty());
  CHECK_THROWS_MATCHES(r->read(r->layout().steps - 1, 0, step), FileError, Catch::Matchers::Message(whole));
}

namespace {

// A reader whose read() answers with where it runs: its process id (or the number of descriptors open
// there) as the file fill count, for the child's count and lifetime.
class ProcessSteps final : public StepReader {
 public:
  explicit ProcessSteps(bool count_descriptors) : count_descriptors_(count_descriptors) {
    layout_.extent = {4, 1, 1};
    layout_.steps = 3;
  }
  const StepLayout& layout() const override { return layout_; }
  bool streams() const override { return true; }
  std::vector<std::filesystem::path> files() const override { return {}; }
  uint64_t read(uint32_t, uint64_t, std::span<float> out) override {
    std::fill(out.begin(), out.end(), 1.0f);
    if (!count_descriptors_) return uint64_t(::getpid());
    uint64_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
    return n;
  }

 private:
  bool count_descriptors_;
  StepLayout layout_;
};

bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

TEST_CASE("an isolated step reader answers every read from one child, which ends with the reader", "[isolated]") {
  pvtc::test::TempDir dir;
  const LibraryCall call{"NetCDF", "netCDF-C", dir / "x.nc", {}, 0};
  auto r = isolated_steps(call, [] { return std::make_unique<ProcessSteps>(false); });
  std::vector<float> v(4);
  const auto child = pid_t(r->read(0, 0, v));
  CHECK(child != ::getpid());
  for (uint32_t i = 0; i < 40; ++i) CHECK(r->read(i % 3, i % 4, std::span(v).first(4 - i % 4)) == uint64_t(child));
  CHECK(v == std::vector<float>(4, 1.0f));
  REQUIRE(process_exists(child));
  r.reset();  // mid-stream: the child is ended and reaped (no zombie either: kill() would find one)
  CHECK_FALSE(process_exists(child));
}

TEST_CASE("an isolated step reader's child killed between reads is the next read's FileError", "[isolated]") {
  pvtc::test::TempDir dir;
  const LibraryCall call{"NetCDF", "netCDF-C", dir / "x.nc", {}, 0};
  auto r = isolated_steps(call, [] { return std::make_unique<ProcessSteps>(false); });
  std::vector<float> v(4);
  const auto child = pid_t(r->read(0, 0, v));
  REQUIRE(::kill(child, SIGKILL) == 0);
  CHECK_THROWS_MATCHES(
      r->read(1, 0, v), FileError,
      Catch::Matchers::Message((dir / "x.nc").string() +
                               ": the NetCDF library (netCDF-C) stopped on this file: SIGKILL (Killed)"));
  CHECK_FALSE(process_exists(child));  // reaped
  // The read after it starts another child, which opens the file again.
  const auto next = pid_t(r->read(2, 0, v));
  CHECK(next != child);
  CHECK(next != ::getpid());
}

TEST_CASE("a second isolated step reader's child holds none of the first's channels", "[isolated]") {
  pvtc::test::TempDir dir;
  const LibraryCall call{"NetCDF", "netCDF-C", dir / "x.nc", {}, 0};
  std::vector<float> v(4);
  auto first = isolated_steps(call, [] { return std::make_unique<ProcessSteps>(true); });
  const uint64_t alone = first->read(0, 0, v);
  // Forked while the first child runs: with the first's request channel open in it, the first child
  // would not see its requests end.
  auto second = isolated_steps(call, [] { return std::make_unique<ProcessSteps>(true); });
  CHECK(second->read(0, 0, v) == alone);
}
