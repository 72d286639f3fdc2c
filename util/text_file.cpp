#include "util/text_file.h"

#include <fstream>
#include <sstream>

#include "util/error.h"

namespace pvtc {

std::string read_text_file(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, what.empty() ? "cannot open" : "cannot open " + what);
  // A directory opens, then reads as empty without an error on the stream: name it rather than parse "".
  if (std::filesystem::is_directory(path))
    throw FileError(path, "is a directory, not " + (what.empty() ? "a file" : what));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path, "read error");
  return text.str();
}

}  // namespace pvtc
