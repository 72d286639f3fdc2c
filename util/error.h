// Errors that reach the user. Every message names the thing at fault (usually a file) and the problem;
// the CLI prints what() and maps the kind to an exit status (cli/exit_status.h).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pvtc {

// A usage problem: bad option values, inconsistent arguments.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A usage problem in a caller's parameters, whose message names them as "{field}" or "{field=value}" (the
// request's field names, in snake case): a library never spells a front end's words. what() writes them as
// Python's keywords do ("field", "field='value'"); the CLI writes them as its flags ("--field value",
// cli/main.cpp), so one message serves both (docs/architecture.md, "Conventions").
class FieldError : public UsageError {
 public:
  explicit FieldError(std::string text);
  // The message with each "{field}" or "{field=value}" replaced by `spell(field, value)` (value empty
  // for the first form).
  std::string spelled(std::string (*spell)(std::string_view field, std::string_view value)) const;

 private:
  std::string text_;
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
