// util/module.h: a linked-in module is found without dlopen; a module file that is not one, or is missing,
// is a ModuleError that names the file, where it looked and why.
#define PVTC_MODULE_BUILTIN
#include "util/module.h"

#include <stdlib.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "tests/support/temp_dir.h"

namespace {

struct TestApi {
  int answer;
};
const TestApi kTestTable{42};

}  // namespace

PVTC_MODULE(unit_test_builtin, kTestTable)

namespace {

// Sets PVTC_MODULE_PATH for one test, restoring it after.
class ModulePath {
 public:
  explicit ModulePath(const std::string& value) {
    if (const char* old = std::getenv("PVTC_MODULE_PATH")) old_ = old, had_ = true;
    setenv("PVTC_MODULE_PATH", value.c_str(), 1);
  }
  ~ModulePath() { had_ ? setenv("PVTC_MODULE_PATH", old_.c_str(), 1) : unsetenv("PVTC_MODULE_PATH"); }

 private:
  std::string old_;
  bool had_ = false;
};

std::string error_of(const std::string& name) {
  try {
    pvtc::load_module(name, "testing");
  } catch (const pvtc::ModuleError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a linked-in module is used without looking for a file") {
  CHECK(pvtc::module_origin("unit_test_builtin").empty());
  CHECK(pvtc::module_api<TestApi>("unit_test_builtin", "testing").answer == 42);
  CHECK(pvtc::module_origin("unit_test_builtin") == "built in");
}

TEST_CASE("PVTC_MODULE_PATH comes first, its empty entries skipped") {
  ModulePath env("/a::/b");
  const auto dirs = pvtc::module_search_path();
  REQUIRE(dirs.size() >= 2);
  CHECK(dirs[0] == "/a");
  CHECK(dirs[1] == "/b");
}

TEST_CASE("a missing or broken module is a ModuleError naming each place looked in") {
  pvtc::test::TempDir dir;
  std::ofstream(dir.path() / "libpvtc_module_unit_test_broken.so") << "not an ELF file";
  ModulePath env(dir.path().string());

  const std::string broken = error_of("unit_test_broken");
  CHECK(broken.find("testing needs the module libpvtc_module_unit_test_broken.so") != std::string::npos);
  CHECK(broken.find((dir.path() / "libpvtc_module_unit_test_broken.so").string() + ": ") != std::string::npos);
  CHECK(broken.find("PVTC_MODULE_PATH") != std::string::npos);

  const std::string missing = error_of("unit_test_missing");
  CHECK(missing.find((dir.path() / "libpvtc_module_unit_test_missing.so").string() + ": not there") !=
        std::string::npos);
  CHECK(pvtc::module_origin("unit_test_missing").empty());
}
