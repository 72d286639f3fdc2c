#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <cctype>
#include <string>

#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"

using namespace pvtc;

TEST_CASE("an abandoned AtomicFile leaves the earlier file intact and no temporary", "[util]") {
  test::TempDir dir;
  auto target = dir / "out.bin";
  test::write_bytes(target, {1, 2, 3});
  {
    AtomicFile f(target);
    f.write(std::vector<uint8_t>{9, 9, 9, 9, 9});
    // destroyed without commit: a crash or an exception half-way
  }
  CHECK(test::read_bytes(target) == std::vector<uint8_t>{1, 2, 3});
  int entries = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path())) (void)e, ++entries;
  CHECK(entries == 1);
}

TEST_CASE("AtomicFile commit replaces the target with the complete content", "[util]") {
  test::TempDir dir;
  auto target = dir / "out.bin";
  test::write_bytes(target, {1, 2, 3});
  AtomicFile f(target);
  f.write(std::vector<uint8_t>{0, 0, 7, 8});
  f.pwrite(0, std::vector<uint8_t>{5, 6});
  f.commit();
  CHECK(test::read_bytes(target) == std::vector<uint8_t>{5, 6, 7, 8});
}

TEST_CASE("AtomicFile into a missing directory is a FileError naming the file", "[util]") {
  test::TempDir dir;
  auto target = dir / "no" / "such" / "out.bin";
  try {
    AtomicFile f(target);
    FAIL("expected a FileError");
  } catch (const FileError& e) {
    CHECK(std::string(e.what()).find("out.bin") != std::string::npos);
  }
}

namespace {
// A pid that ran and has exited (reaped), so no process has it until the kernel's pid counter wraps.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

std::string temporary_prefix(const std::filesystem::path& target) {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::string h;
  for (const char* c = host; *c && h.size() < 32; ++c)
    h += (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.') ? *c : '_';
  return "." + target.filename().string() + ".tmp-" + (h.empty() ? "host" : h) + "-";
}
}  // namespace

TEST_CASE("AtomicFile removes a killed writer's temporary of the same target, nothing else", "[util]") {
  test::TempDir dir;
  auto target = dir / "out.bin";
  test::write_bytes(target, {1, 2, 3});
  const std::string prefix = temporary_prefix(target);
  const std::string stale = prefix + std::to_string(dead_pid()) + "-AbC123";
  const std::string live = prefix + std::to_string(::getppid()) + "-AbC123";  // the test runner's parent runs
  const std::string other_host = ".out.bin.tmp-elsewhere.example-" + std::to_string(dead_pid()) + "-AbC123";
  const std::string other_target = temporary_prefix(dir / "other.bin") + std::to_string(dead_pid()) + "-AbC123";
  for (const auto& name : {stale, live, other_host, other_target}) test::write_bytes(dir / name, {7});

  AtomicFile f(target);
  f.write(std::vector<uint8_t>{4});
  CHECK_FALSE(std::filesystem::exists(dir / stale));
  CHECK(std::filesystem::exists(dir / live));
  CHECK(std::filesystem::exists(dir / other_host));
  CHECK(std::filesystem::exists(dir / other_target));
  CHECK(f.temporary().filename().string().rfind(prefix + std::to_string(::getpid()) + "-", 0) == 0);
  f.commit();
  CHECK(test::read_bytes(target) == std::vector<uint8_t>{4});
}

TEST_CASE("AtomicDirectory: the set appears whole on commit, an abandoned one leaves the earlier set", "[util]") {
  test::TempDir dir;
  const auto target = dir / "set";
  const auto entries = [&] {
    size_t n = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path())) (void)e, ++n;
    return n;
  };
  {
    AtomicDirectory d(target);
    CHECK(!std::filesystem::exists(target));
    write_file_atomic(d.path() / "a", std::vector<uint8_t>{1});
    d.commit();  // no earlier directory: a plain rename
  }
  CHECK(test::read_bytes(target / "a") == std::vector<uint8_t>{1});
  {
    AtomicDirectory d(target / "");  // "set/" names the same directory
    write_file_atomic(d.path() / "b", std::vector<uint8_t>{2});
    // destroyed without commit: a failure half-way
  }
  CHECK(std::filesystem::exists(target / "a"));
  CHECK(!std::filesystem::exists(target / "b"));
  CHECK(entries() == 1);
  {
    AtomicDirectory d(target);
    write_file_atomic(d.path() / "b", std::vector<uint8_t>{2});
    d.commit();  // replaces the earlier directory as a whole
  }
  CHECK(!std::filesystem::exists(target / "a"));
  CHECK(test::read_bytes(target / "b") == std::vector<uint8_t>{2});
  CHECK(entries() == 1);
  // A killed writer's temporary directory (a PID that no longer runs) is removed by the next writer.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string h;
  for (const char* c = host; *c && h.size() < 32; ++c) h += std::isalnum((unsigned char)*c) || *c == '.' ? *c : '_';
  const auto stale = dir / (".set.tmp-" + h + "-" + std::to_string(child) + "-abcdef");
  std::filesystem::create_directories(stale / "sub");
  {
    AtomicDirectory d(target);
    CHECK(!std::filesystem::exists(stale));
  }
  CHECK(entries() == 1);
}
