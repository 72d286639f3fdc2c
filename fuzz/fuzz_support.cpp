#include "fuzz/fuzz_support.h"

#include <unistd.h>

#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "util/isolated.h"

namespace pvtc::fuzz {

namespace {

// One thread for TBB's parallel loops (the decoders use them): a target runs one small input at a time,
// and worker threads would only contend with the fuzzer for the cores, at a fraction of its speed.
const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);

// The parsers in this process, not in a child (util/isolated.h): libFuzzer's coverage and the sanitizers
// must see inside the libraries, and an abort there is a finding of the library's target.
[[maybe_unused]] const bool in_process = (set_isolation(false), true);

std::filesystem::path make_scratch_dir() {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pvtc-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(scratch_dir(), ec);
  });
  return dir;
}

}  // namespace

const std::filesystem::path& scratch_dir() {
  // Never destroyed. make_scratch_dir() registers the removal with atexit before this static is constructed,
  // so at exit the handler runs after a static path's destructor would have: it read a destroyed path, and
  // remove_all of whatever that memory then held once emptied the replay tests' working directory
  // (build/fuzz/, executables and all).
  static const std::filesystem::path* const dir = new std::filesystem::path(make_scratch_dir());
  return *dir;
}

std::filesystem::path write_scratch(std::string_view name, const uint8_t* data, size_t size) {
  std::filesystem::path p = scratch_dir() / std::string(name);
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(p.c_str());
    std::abort();  // the harness itself failed, not the code under test
  }
  return p;
}

bool for_another_library(const uint8_t* data, size_t size) {
  const auto starts = [&](size_t at, std::string_view magic) {
    return size >= at + magic.size() && std::memcmp(data + at, magic.data(), magic.size()) == 0;
  };
  return (starts(0, "CDF") && size >= 4 && (data[3] == 1 || data[3] == 2 || data[3] == 5)) ||
         starts(0, std::string_view("\x89HDF\r\n\x1a\n", 8)) || starts(128, "DICM") ||
         starts(0, std::string_view("\x20\x42\x44\x56\0\0\0\0", 8));
}

}  // namespace pvtc::fuzz

// teem (Debian libteem 1.12) leaks inside nrrdRead on malformed input: its header field parsers' scratch
// (airMop) on several error paths, its gzip state on a corrupt stream. A few KB per bad file, allocated
// and lost inside teem, not pvtc's to free (docs/fuzzing.md, "Findings"). Every target that detects by
// content can reach it. teem has no frame pointers, so a leak's recorded stack ends in teem: the
// suppression is of blocks teem allocated. pvtc holds every Nrrd it gets in a unique_ptr
// (io/teem_support.h); every other sanitizer report stays a finding.
extern "C" const char* __lsan_default_suppressions() { return "leak:libteem.so\n"; }
