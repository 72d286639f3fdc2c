// A whole small text file (a suite, a fails list, a transfer function, a result) read into memory, or a
// FileError naming the file.
#pragma once

#include <filesystem>
#include <string>

namespace pvtc {

// `what` names the file's role in the open error ("the suite file": "PATH: cannot open the suite file").
std::string read_text_file(const std::filesystem::path& path, const std::string& what = {});

}  // namespace pvtc
