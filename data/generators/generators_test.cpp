#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include <tbb/task_arena.h>

#include "data/generators/datasets.h"
#include "data/generators/marschner_lobb.h"
#include "util/error.h"

using namespace pvtc;
using namespace pvtc::data;

namespace {
GenerateOptions small(uint64_t seed, uint32_t steps = 4) {
  GenerateOptions o;
  o.size = Extent3{24, 20, 16};
  o.steps = steps;
  o.seed = seed;
  return o;
}

double mean_abs_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += std::fabs(double(a[i]) - b[i]);
  return s / double(a.size());
}

float max_of(const FloatAnimation& a) {
  float m = -INFINITY;
  for (const auto& s : a.steps)
    for (float v : s) m = std::max(m, v);
  return m;
}
}  // namespace

TEST_CASE("the registry holds the thesis's data sets with their sizes") {
  std::set<std::string> names;
  for (const auto& d : datasets()) {
    CHECK(names.insert(std::string(d.name)).second);
    CHECK_FALSE(d.description.empty());
  }
  REQUIRE(find_dataset("vortex") != nullptr);
  CHECK(find_dataset("vortex")->default_size == Extent3{128, 128, 128});
  CHECK(find_dataset("vortex")->default_steps == 98);
  CHECK(find_dataset("jet")->default_size == Extent3{104, 129, 129});
  CHECK(find_dataset("jet")->default_steps == 150);
  CHECK(find_dataset("head")->default_size == Extent3{256, 256, 256});
  CHECK(find_dataset("head")->default_steps == 1);
  CHECK(find_dataset("marschner-lobb")->default_size == Extent3{41, 41, 41});
  CHECK(find_dataset("nonesuch") == nullptr);
  CHECK_THROWS_AS(generate("nonesuch"), UsageError);
  GenerateOptions zero = small(1, 0);
  CHECK_THROWS_AS(generate("vortex", zero), UsageError);
}

TEST_CASE("generators honour size and steps and give finite values") {
  for (const auto& d : datasets()) {
    INFO(d.name);
    FloatAnimation a = generate(d.name, small(3, 5));
    CHECK(a.extent == Extent3{24, 20, 16});
    REQUIRE(a.step_count() == 5);
    a.validate();
    for (const auto& s : a.steps)
      for (float v : s) REQUIRE(std::isfinite(v));
    CHECK(max_of(a) > 0);
  }
}

TEST_CASE("generators are deterministic: same seed same bytes, another seed other bytes") {
  for (std::string_view name : {"vortex", "jet", "head"}) {
    INFO(name);
    FloatAnimation a = generate(name, small(7));
    FloatAnimation b = generate(name, small(7));
    CHECK(a.steps == b.steps);
    FloatAnimation c = generate(name, small(8));
    CHECK(a.steps != c.steps);
  }
}

TEST_CASE("generation does not depend on the thread count") {
  FloatAnimation many = generate("jet", small(5, 3));
  FloatAnimation one;
  tbb::task_arena single(1);
  single.execute([&] { one = generate("jet", small(5, 3)); });
  CHECK(one.steps == many.steps);
}

TEST_CASE("the vortex field changes over time and stays non-negative") {
  FloatAnimation a = generate("vortex", small(1, 6));
  const float peak = max_of(a);
  for (uint32_t t = 1; t < a.step_count(); ++t) CHECK(mean_abs_difference(a.steps[t - 1], a.steps[t]) > 1e-4 * peak);
  CHECK(mean_abs_difference(a.steps.front(), a.steps.back()) > 1e-3 * peak);
  for (const auto& s : a.steps)
    for (float v : s) REQUIRE(v >= 0);
}

TEST_CASE("static data sets repeat their volume") {
  FloatAnimation a = generate("head", small(2, 3));
  CHECK(a.steps[0] == a.steps[1]);
  CHECK(a.steps[0] == a.steps[2]);
}

TEST_CASE("Marschner-Lobb matches its closed form") {
  // Known values on the z axis: rho_r(0) = cos(2 pi 6) = 1, so rho = (1 - sin(pi z/2) + 0.5) / 2.5.
  CHECK(marschner_lobb(0, 0, 0) == Approx(0.6).margin(1e-12));
  CHECK(marschner_lobb(0, 0, 1) == Approx(0.2).margin(1e-12));
  CHECK(marschner_lobb(0, 0, -1) == Approx(1.0).margin(1e-12));

  GenerateOptions o;
  FloatAnimation a = generate("marschner-lobb", o);
  REQUIRE(a.extent == Extent3{41, 41, 41});
  auto closed_form = [](double x, double y, double z) {
    const double pi = std::numbers::pi, fm = 6, alpha = 0.25;
    double r = std::sqrt(x * x + y * y);
    return (1 - std::sin(pi * z / 2) + alpha * (1 + std::cos(2 * pi * fm * std::cos(pi * r / 2)))) / (2 * (1 + alpha));
  };
  const uint32_t points[][3] = {{20, 20, 20}, {0, 0, 0}, {40, 40, 40}, {3, 17, 29}, {31, 8, 12}, {20, 40, 0}};
  for (const auto& p : points) {
    double x = -1 + 2.0 * p[0] / 40, y = -1 + 2.0 * p[1] / 40, z = -1 + 2.0 * p[2] / 40;
    CHECK(a.steps[0][a.extent.index(p[0], p[1], p[2])] == Approx(closed_form(x, y, z)).margin(1e-6));
  }
  CHECK(a.steps[0][a.extent.index(20, 20, 20)] == Approx(0.6).margin(1e-6));
}
