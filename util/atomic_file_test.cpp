#include <catch2/catch.hpp>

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
