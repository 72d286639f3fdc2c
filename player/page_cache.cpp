#include "player/page_cache.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "util/error.h"

namespace pvtc::player {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

Fd open_or_throw(const std::filesystem::path& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  return f;
}

}  // namespace

double resident_fraction(const std::filesystem::path& path) {
  Fd f = open_or_throw(path);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw FileError(path, std::string("cannot stat: ") + std::strerror(errno));
  if (st.st_size == 0) return 0.0;
  const size_t size = size_t(st.st_size), page = size_t(::sysconf(_SC_PAGESIZE));
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, f.fd, 0);
  if (map == MAP_FAILED) throw FileError(path, std::string("cannot map: ") + std::strerror(errno));
  std::vector<unsigned char> vec((size + page - 1) / page);
  const int rc = ::mincore(map, size, vec.data());
  const int err = errno;
  ::munmap(map, size);
  if (rc != 0) throw FileError(path, std::string("mincore failed: ") + std::strerror(err));
  size_t resident = 0;
  for (unsigned char v : vec) resident += v & 1;
  return double(resident) / double(vec.size());
}

CacheDrop drop_file_cache(const std::filesystem::path& path) {
  CacheDrop d;
  d.resident_before = resident_fraction(path);
  {
    Fd f = open_or_throw(path);
    ::fdatasync(f.fd);  // dirty pages are not dropped; a file just written may still have some
    const int rc = ::posix_fadvise(f.fd, 0, 0, POSIX_FADV_DONTNEED);
    if (rc != 0) throw FileError(path, std::string("posix_fadvise(DONTNEED) failed: ") + std::strerror(rc));
  }
  d.resident_after = resident_fraction(path);
  return d;
}

}  // namespace pvtc::player
