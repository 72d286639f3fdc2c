#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "tests/support/temp_dir.h"
#include "util/error.h"
#include "util/text_file.h"

using namespace pvtc;

TEST_CASE("read_text_file returns the bytes and names a file it cannot read", "[util]") {
  const test::TempDir dir;
  const std::string bytes = std::string("line one\r\nline two\n") + '\0' + "after a NUL";
  std::ofstream(dir / "a.txt", std::ios::binary) << bytes;
  CHECK(read_text_file(dir / "a.txt") == bytes);
  CHECK(read_text_file(dir / "a.txt", "the suite file") == bytes);
  try {
    read_text_file(dir / "missing.json", "the suite file");
    FAIL("no error for a missing file");
  } catch (const FileError& e) {
    CHECK(e.file() == dir / "missing.json");
    CHECK_THAT(e.what(), Catch::EndsWith("missing.json: cannot open the suite file"));
  }
  CHECK_THROWS_WITH(read_text_file(dir / "missing.json"), Catch::EndsWith("missing.json: cannot open"));
  CHECK_THROWS_WITH(read_text_file(dir.path(), "the fails list"),  // a directory opens, then reads as empty
                    Catch::EndsWith("is a directory, not the fails list"));
}
