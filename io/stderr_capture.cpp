#include "io/stderr_capture.h"

#include <unistd.h>

namespace pvtc::io {

namespace {
std::mutex capture_mutex;
}

StderrCapture::StderrCapture() : lock_(capture_mutex) {
  std::fflush(stderr);
  sink_ = std::tmpfile();
  if (!sink_) return;  // nothing captured: the library's lines stay on stderr, as before
  saved_fd_ = dup(STDERR_FILENO);
  if (saved_fd_ < 0 || dup2(fileno(sink_), STDERR_FILENO) < 0) {
    if (saved_fd_ >= 0) close(saved_fd_);
    saved_fd_ = -1;
    std::fclose(sink_);
    sink_ = nullptr;
  }
}

StderrCapture::~StderrCapture() {
  if (saved_fd_ >= 0) {
    std::fflush(stderr);
    dup2(saved_fd_, STDERR_FILENO);
    close(saved_fd_);
  }
  if (sink_) std::fclose(sink_);
}

std::string StderrCapture::text() {
  if (!sink_) return {};
  std::fflush(stderr);
  std::string all;
  char buf[4096];
  std::rewind(sink_);
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, sink_)) > 0 && all.size() < 65536) all.append(buf, n);
  std::fseek(sink_, 0, SEEK_END);
  std::string out;
  size_t start = 0;
  while (start < all.size()) {
    size_t end = all.find('\n', start);
    if (end == std::string::npos) end = all.size();
    std::string line = all.substr(start, end - start);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r' || line.back() == '\t')) line.pop_back();
    if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
    start = end + 1;
  }
  if (out.size() > 1000) out = out.substr(0, 1000) + " ...";
  return out;
}

std::string library_said(const std::string& library, const std::string& captured) {
  return captured.empty() ? std::string() : " (" + library + ": " + captured + ")";
}

}  // namespace pvtc::io
