#include "reference/layer_select.h"

#include <cmath>

#include <catch2/catch.hpp>

using namespace pvtc::reference;

TEST_CASE("select_layer rounds exact halves to even; the GL rule rounds them up", "[layer]") {
  CHECK(select_layer(0.5f, 8) == 0);
  CHECK(select_layer(1.5f, 8) == 2);
  CHECK(select_layer(2.5f, 8) == 2);
  CHECK(select_layer(3.5f, 8) == 4);
  CHECK(select_layer_gl_spec(0.5f, 8) == 1);
  CHECK(select_layer_gl_spec(1.5f, 8) == 2);
  CHECK(select_layer_gl_spec(2.5f, 8) == 3);
  CHECK(select_layer_gl_spec(3.5f, 8) == 4);
}

TEST_CASE("select_layer agrees with the GL rule away from halves, and clamps", "[layer]") {
  for (int i = -40; i <= 120; ++i) {
    const float r = i * 0.1f + 0.013f;
    CHECK(select_layer(r, 8) == select_layer_gl_spec(r, 8));
  }
  CHECK(select_layer(-3.0f, 8) == 0);
  CHECK(select_layer(7.5f, 8) == 7);
  CHECK(select_layer(1e30f, 8) == 7);
  CHECK(select_layer(std::nanf(""), 8) == 0);
  CHECK(select_layer(0.7f, 1) == 0);
}
