#include <catch2/catch.hpp>

#include <cmath>

#include "codec/ccc.h"

using namespace pvtc;

TEST_CASE("exact CCC: corrections −7..+8 LSB", "[codec][ccc]") {
  for (int k = 0; k < 16; ++k) CHECK(ccc_offset(CccFormula::Exact, k) == k - 7);
  CHECK(ccc_correct8(CccFormula::Exact, 3, 0) == 0);  // clamped
  CHECK(ccc_correct8(CccFormula::Exact, 250, 15) == 255);
  CHECK(ccc_correct8(CccFormula::Exact, 100, 7) == 100);
}

TEST_CASE("thesis CCC: 8-bit form is v − 7 + 17k/16 rounded half up", "[codec][ccc]") {
  const int want[16] = {-7, -6, -5, -4, -3, -2, -1, 0, 2, 3, 4, 5, 6, 7, 8, 9};
  for (int k = 0; k < 16; ++k) {
    CHECK(ccc_offset(CccFormula::Thesis, k) == want[k]);
    for (int v = 7; v < 247; ++v)
      CHECK(int(ccc_correct8(CccFormula::Thesis, v, k)) == int(std::floor(v + 17.0 * k / 16.0 - 7.0 + 0.5)));
  }
}

TEST_CASE("float forms agree with the 8-bit forms after rounding to 8 bits (except the thesis tie)", "[codec][ccc]") {
  for (CccFormula f : {CccFormula::Exact, CccFormula::Thesis})
    for (int k = 0; k < 16; ++k)
      for (int v = 0; v < 256; ++v) {
        const float a = float(17 * k) * float(1.0 / 255.0);
        const float x = ccc_correct_float(f, float(v) * float(1.0 / 255.0), a) * 255.0f;
        const int r = int(std::clamp(std::nearbyint(x), 0.0f, 255.0f));  // RGBA8 output rounding (SPEC §7)
        const int want = ccc_correct8(f, v, k);
        if (f == CccFormula::Thesis && k == 8) {
          CHECK(std::abs(r - want) <= 1);  // x is within an ulp of a tie
        } else {
          INFO("formula " << to_string(f) << " v " << v << " k " << k << " x " << x);
          CHECK(r == want);
        }
      }
}

TEST_CASE("the CCC constants and the fixed-point form come from one definition", "[ccc]") {
  CHECK(pvtc::ccc_float_constants(pvtc::CccFormula::Exact).scale == float(15.0 / 255.0));
  CHECK(pvtc::ccc_float_constants(pvtc::CccFormula::Thesis).scale == 1.0f / 16.0f);
  CHECK(pvtc::ccc_float_constants(pvtc::CccFormula::Exact).bias == float(7.0 / 255.0));
  // Exact formula, 8-bit alpha 17k: the correction is k − 7 LSB, so the value is (c + k − 7)/255 up to fp32.
  for (int c = 0; c < 256; c += 15)
    for (int k = 0; k < 16; ++k) {
      const float v = pvtc::ccc_correct_fixed8(pvtc::CccFormula::Exact, c, 17 * k);
      CHECK(std::abs(double(v) * 255.0 - (c + pvtc::ccc_offset(pvtc::CccFormula::Exact, k))) < 1e-3);
    }
}
