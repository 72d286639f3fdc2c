#include "reference/driver_model.h"

#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "reference/renderer.h"
#include "util/error.h"

using namespace pvtc::reference;

TEST_CASE("the driver-model table: unique names, the software rows render, the others are bounds", "[driver-model]") {
  std::set<std::string> names;
  for (const auto& m : kDriverModels) CHECK(names.insert(std::string(m.name)).second);
  CHECK(llvmpipe_model().name == "llvmpipe");
  CHECK(driver_model("llvmpipe").renders());
  CHECK(driver_model("softpipe").renders());
  for (const char* n : {"nvidia", "amd", "intel"}) {
    CHECK_FALSE(driver_model(n).renders());
    CHECK(driver_model(n).filter == FilterModel::Bounds);
  }
  CHECK(driver_model("softpipe").decode == pvtc::DecodeProfile::Ideal);
  CHECK(driver_model("llvmpipe").decode == pvtc::DecodeProfile::Llvmpipe);
  CHECK_THROWS_AS(driver_model("voodoo"), pvtc::UsageError);
  CHECK(find_driver_model("voodoo") == nullptr);
}

TEST_CASE("softpipe's colour tiles stay resident up to 320x640 and collide beyond", "[driver-model][softpipe]") {
  CHECK(float_tiles_resident(320, 640));
  CHECK(float_tiles_resident(48, 40));
  CHECK(float_tiles_resident(1024, 64));        // one row of 16 tiles: slots 0..15
  CHECK_FALSE(float_tiles_resident(384, 128));  // tile (5, 0) and tile (0, 1) share slot 5
  CHECK_FALSE(float_tiles_resident(512, 512));
  CHECK_NOTHROW(check_renders(driver_model("softpipe"), 320, 640));
  CHECK_THROWS_AS(check_renders(driver_model("softpipe"), 512, 512), pvtc::UnsupportedError);
  CHECK_NOTHROW(check_renders(driver_model("llvmpipe"), 4096, 4096));
  CHECK_THROWS_AS(check_renders(driver_model("nvidia"), 8, 8), pvtc::UnsupportedError);
}
