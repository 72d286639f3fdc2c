/* LD_PRELOAD shim for tests/fault/fsync_fails.sh: fsync and fdatasync of a file under $PVTC_FAULT_FSYNC_DIR
 * fail with ENOSPC, as they do when a full disk (delayed allocation) or NFS reports only at the flush. Every
 * other call goes to libc. fsync is called directly by util/atomic_file.cpp, so interposing it is reliable
 * (unlike write, which glibc's stdio calls internally). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fd_under_dir.h"

static int under_fault_dir(int fd) { return fd_under_dir(fd, getenv("PVTC_FAULT_FSYNC_DIR")); }

/* ENOSPC for a file under the fault directory, else the real call `name` (looked up once in *real). */
static int fail_or_call(int fd, int (**real)(int), const char* name) {
  if (under_fault_dir(fd)) {
    errno = ENOSPC;
    return -1;
  }
  if (!*real) *real = (int (*)(int))dlsym(RTLD_NEXT, name);
  return (*real)(fd);
}

int fsync(int fd) {
  static int (*real)(int);
  return fail_or_call(fd, &real, "fsync");
}

int fdatasync(int fd) {
  static int (*real)(int);
  return fail_or_call(fd, &real, "fdatasync");
}
