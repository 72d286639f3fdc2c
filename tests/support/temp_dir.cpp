#include "tests/support/temp_dir.h"

#include <stdlib.h>
#include <stdexcept>

namespace pvtc::test {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "pvtc-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace pvtc::test
