// Libraries that report problems by printing to stderr (libnifti's "** ERROR: ..." lines) instead of
// returning them: while a StderrCapture lives, file descriptor 2 goes to a temporary file, and text()
// returns what the library printed, so the reader can put it into its FileError instead of leaving it on
// the user's terminal. One capture at a time (a mutex); nothing else should print meanwhile.
#pragma once

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

namespace pvtc::io {

class StderrCapture {
 public:
  StderrCapture();
  ~StderrCapture();  // restores stderr
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // What was printed so far, lines joined by "; ", without trailing blanks (stderr stays captured).
  std::string text();

 private:
  std::unique_lock<std::mutex> lock_;
  std::FILE* sink_ = nullptr;
  int saved_fd_ = -1;
};

// " (libnifti: ** ERROR: ...)" for a non-empty capture, "" otherwise: appended to an error message.
std::string library_said(const std::string& library, const std::string& captured);

}  // namespace pvtc::io
