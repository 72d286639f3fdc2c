#include <catch2/catch.hpp>

#include "io/options.h"

using namespace pvtc;
using namespace pvtc::io;

TEST_CASE("sizes parse as XxYxZ of positive integers") {
  CHECK(parse_extent("104x129x129") == Extent3{104, 129, 129});
  CHECK(parse_extent("1x1x1") == Extent3{1, 1, 1});
  for (const char* bad : {"", "1x1", "1x1x1x1", "0x1x1", "-1x2x3", "1x2x", "ax2x3", "1 x2x3", "4294967296x1x1"})
    CHECK_FALSE(parse_extent(bad));
}

TEST_CASE("voxel types and spacings parse") {
  CHECK(parse_voxel_type("int16") == VoxelType::I16);
  CHECK(parse_voxel_type("float64") == VoxelType::F64);
  CHECK(parse_voxel_type("uint16") == VoxelType::U16);
  CHECK_FALSE(parse_voxel_type("int32"));
  CHECK(parse_spacing("1,2.5,0.5") == Spacing3{1, 2.5, 0.5});
  for (const char* bad : {"", "1,2", "1,2,3,4", "1,0,1", "1,-2,1", "1,x,1", "1,nan,1", "1,inf,1"})
    CHECK_FALSE(parse_spacing(bad));
}
