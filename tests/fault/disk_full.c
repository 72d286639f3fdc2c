/* LD_PRELOAD shim for tests/fault/disk_full_stream.sh: a disk that fills. Files under $PVTC_FAULT_FULL_DIR
 * share $PVTC_FAULT_FULL_KB KiB of free space; the write that crosses it is short (what still fits), the
 * next fails with ENOSPC, as on a real full disk. Unlike RLIMIT_FSIZE (disk_full.sh), which caps each file
 * and gives EFBIG, this is the errno and message a user meets, and the space is shared by every file the
 * command writes there (a part file and a merge's output alike). util/atomic_file.cpp calls write and pwrite
 * directly, so interposing them is reliable for pvtc's own outputs. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "fd_under_dir.h"

static atomic_llong used;

static int under_full_dir(int fd) { return fd_under_dir(fd, getenv("PVTC_FAULT_FULL_DIR")); }

/* How many of `count` bytes still fit (0: none, so ENOSPC); count itself outside the full directory. */
static size_t room(int fd, size_t count) {
  if (!under_full_dir(fd)) return count;
  const char* kb = getenv("PVTC_FAULT_FULL_KB");
  const long long free_bytes = (kb ? atoll(kb) : 0) * 1024;
  const long long before = atomic_fetch_add(&used, (long long)count);
  if (before >= free_bytes) return 0;
  return before + (long long)count <= free_bytes ? count : (size_t)(free_bytes - before);
}

ssize_t write(int fd, const void* buf, size_t count) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const size_t n = room(fd, count);
  if (n == 0 && count > 0) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  const size_t n = room(fd, count);
  if (n == 0 && count > 0) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off_t offset) { return pwrite(fd, buf, count, offset); }
