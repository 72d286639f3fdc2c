// Errors that reach the user. Every message names the thing at fault (usually a file) and the problem;
// the CLI prints what() and maps the kind to an exit status (cli/exit_status.h).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace pvtc {

// A usage problem: bad option values, inconsistent arguments.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Input that is malformed, truncated, corrupt or inconsistent, or a file that cannot be read or written.
class FileError : public std::runtime_error {
 public:
  FileError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// A requested feature is missing (no EGL display, no GL 4.5, an extension the driver lacks).
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pvtc
