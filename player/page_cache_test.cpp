#include <catch2/catch.hpp>

#include <fstream>
#include <vector>

#include "player/page_cache.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "util/error.h"

using namespace pvtc;

TEST_CASE("a file just written and read is resident; the drop reports fractions of its pages", "[player]") {
  test::TempDir dir;
  const auto path = dir / "f.bin";
  test::write_bytes(path, std::vector<uint8_t>(1 << 20, 7));
  (void)test::read_bytes(path);
  CHECK(player::resident_fraction(path) > 0.5);
  const player::CacheDrop d = player::drop_file_cache(path);
  CHECK(d.resident_before > 0.5);
  CHECK(d.resident_after >= 0.0);
  CHECK(d.resident_after <= 1.0);
}

TEST_CASE("a missing file is a FileError naming it", "[player]") {
  CHECK_THROWS_AS(player::resident_fraction("/nonexistent/x.pvtc"), FileError);
}
