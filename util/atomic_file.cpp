#include "util/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.h"

namespace pvtc {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::string pattern = (dir / ("." + target_.filename().string() + ".tmp-XXXXXX")).string();
  fd_ = ::mkstemp(pattern.data());
  if (fd_ < 0) throw FileError(target_, "cannot create a temporary file beside it: " + errno_text());
  temp_ = pattern;
  ::fchmod(fd_, 0644);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temp_.c_str());
  }
}

void AtomicFile::fail(const std::string& what) {
  std::string msg = what + ": " + errno_text();
  ::close(fd_);
  ::unlink(temp_.c_str());
  fd_ = -1;
  throw FileError(target_, msg + " (nothing was written under this name)");
}

void AtomicFile::write(std::span<const uint8_t> bytes) {
  pwrite(size_, bytes);
}

void AtomicFile::pwrite(uint64_t offset, std::span<const uint8_t> bytes) {
  if (fd_ < 0) throw FileError(target_, "write after the file was closed");
  const uint8_t* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::pwrite(fd_, p, left, off_t(offset));
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    p += n;
    left -= size_t(n);
    offset += uint64_t(n);
  }
  if (offset > size_) size_ = offset;
}

void AtomicFile::commit() {
  if (fd_ < 0) throw FileError(target_, "commit after the file was closed");
  if (::fsync(fd_) != 0) fail("fsync failed");
  if (::close(fd_) != 0) {
    fd_ = -1;
    ::unlink(temp_.c_str());
    throw FileError(target_, "close failed: " + errno_text());
  }
  fd_ = -1;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    std::string msg = errno_text();
    ::unlink(temp_.c_str());
    throw FileError(target_, "cannot rename the finished temporary file into place: " + msg);
  }
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_file_atomic(const std::filesystem::path& target, std::span<const uint8_t> bytes) {
  AtomicFile f(target);
  f.write(bytes);
  f.commit();
}

}  // namespace pvtc
