#include "util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "util/error.h"

namespace pvtc {

namespace {
std::string errno_text() { return std::strerror(errno); }

// The host part of a temporary's name: its owner's pid means something only on the same host (NFS) and,
// since a container has a host name of its own, in the same pid namespace.
std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "host";
  std::string h;
  for (const char* c = buf; *c && h.size() < 32; ++c)
    h += (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.') ? *c : '_';
  return h.empty() ? "host" : h;
}

// Removes the temporaries a writer of the same target left when it was killed (SIGKILL, power loss) before
// it could clean up: names ".NAME.tmp-HOST-PID-XXXXXX" of this host whose PID no longer runs. A live
// writer's temporary, and one of another host, are left alone; failures are ignored (only a clean-up).
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + 7 || name.compare(0, prefix.size(), prefix) != 0) continue;
    // What follows the prefix is "PID-XXXXXX" (mkstemp's six characters).
    if (name[name.size() - 7] != '-') continue;
    const std::string pid_text = name.substr(prefix.size(), name.size() - prefix.size() - 7);
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = pid_t(std::stol(pid_text));
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // running, or not ours to signal (EPERM): alive
    std::filesystem::remove_all(it->path(), ec);          // an AtomicDirectory's temporary is a directory
    ec.clear();
  }
}

void fsync_directory(const std::filesystem::path& dir) {
  int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  const std::string host = host_name();
  remove_stale_temporaries(dir, "." + target_.filename().string() + ".tmp-" + host + "-");
  std::string pattern =
      (dir / ("." + target_.filename().string() + ".tmp-" + host + "-" + std::to_string(::getpid()) + "-XXXXXX"))
          .string();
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

void AtomicFile::write(std::span<const uint8_t> bytes) { pwrite(size_, bytes); }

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
  fsync_directory(target_.parent_path());  // the new name itself, for a crash right after
}

void write_file_atomic(const std::filesystem::path& target, std::span<const uint8_t> bytes) {
  AtomicFile f(target);
  f.write(bytes);
  f.commit();
}

}  // namespace pvtc

namespace pvtc {

AtomicDirectory::AtomicDirectory(std::filesystem::path target) : target_(std::move(target)) {
  target_ = target_.lexically_normal();
  if (target_.filename().empty()) target_ = target_.parent_path();  // "set/"
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  const std::string prefix = "." + target_.filename().string() + ".tmp-" + host_name() + "-";
  remove_stale_temporaries(dir, prefix);
  std::string pattern = (dir / (prefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw FileError(target_, "cannot create a temporary directory beside it: " + errno_text());
  temp_ = pattern;
  ::chmod(temp_.c_str(), 0755);
  open_ = true;
}

AtomicDirectory::~AtomicDirectory() {
  if (open_) {
    std::error_code ec;
    std::filesystem::remove_all(temp_, ec);
  }
}

void AtomicDirectory::commit() {
  if (!open_) throw FileError(target_, "commit after the directory was committed");
  fsync_directory(temp_);
  std::error_code ec;
  const bool exists = std::filesystem::exists(std::filesystem::symlink_status(target_, ec));
  if (exists && !std::filesystem::is_directory(std::filesystem::symlink_status(target_, ec)))
    throw FileError(target_, "is not a directory; nothing was written under this name");
  if (!exists) {
    if (::rename(temp_.c_str(), target_.c_str()) != 0)
      throw FileError(target_, "cannot rename the finished temporary directory into place: " + errno_text());
  } else if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS)
      throw FileError(target_, "cannot exchange the finished temporary directory with it: " + errno_text());
    // No exchange on this file system: the earlier directory aside, then the new one in place.
    const std::filesystem::path old = temp_.string() + ".old";
    if (::rename(target_.c_str(), old.c_str()) != 0)
      throw FileError(target_, "cannot move the earlier directory aside: " + errno_text());
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
      const std::string msg = errno_text();
      ::rename(old.c_str(), target_.c_str());
      throw FileError(target_, "cannot rename the finished temporary directory into place: " + msg);
    }
    temp_ = old;
  }
  // temp_ now names the earlier directory (or nothing): removed.
  std::filesystem::remove_all(temp_, ec);
  open_ = false;
  fsync_directory(target_.parent_path());
}

}  // namespace pvtc
