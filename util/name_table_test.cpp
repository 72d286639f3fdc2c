#include "util/name_table.h"

#include <catch2/catch.hpp>
#include <string>

namespace pvtc {
namespace {

enum class Fruit : uint8_t { Apple, Pear, Plum };
constexpr NameEntry<Fruit> kFruits[] = {{Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Plum, "plum"}};

std::string as_flag(std::string_view field, std::string_view value) {
  return "--" + std::string(field) + (value.empty() ? "" : " " + std::string(value));
}

TEST_CASE("a name table names, parses and lists its values", "[util][name_table]") {
  STATIC_REQUIRE(name_in(kFruits, Fruit::Pear, "?") == "pear");
  STATIC_REQUIRE(value_in(kFruits, "plum") == Fruit::Plum);
  CHECK_FALSE(value_in(kFruits, "Plum").has_value());
  CHECK(names_of(kFruits) == "apple, pear or plum");
  CHECK(names_of(kFruits, ", ") == "apple, pear, plum");
  CHECK(name_list(kFruits) == std::vector<std::string>{"apple", "pear", "plum"});
  CHECK(parse_or_throw(kFruits, "apple", "fruit") == Fruit::Apple);
}

TEST_CASE("an unknown name is a FieldError that lists the table", "[util][name_table]") {
  try {
    parse_or_throw(kFruits, "kiwi", "fruit");
    FAIL("no error");
  } catch (const FieldError& e) {
    CHECK(std::string(e.what()) == "fruit must be apple, pear or plum, not 'kiwi'");
    CHECK(e.spelled(as_flag) == "--fruit must be apple, pear or plum, not 'kiwi'");
  }
}

TEST_CASE("a FieldError names fields and their values in each front end's words", "[util][name_table]") {
  const FieldError e("{texture=vtc} applies to {renderer=gl} only; see {step}");
  CHECK(std::string(e.what()) == "texture='vtc' applies to renderer='gl' only; see step");
  CHECK(e.spelled(as_flag) == "--texture vtc applies to --renderer gl only; see --step");
  const UsageError& usage = e;  // caught as a UsageError where no front end spells it
  CHECK(std::string(usage.what()) == e.what());
  CHECK(FieldError("an unclosed { brace").spelled(as_flag) == "an unclosed { brace");
}

}  // namespace
}  // namespace pvtc
