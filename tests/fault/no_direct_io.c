/* LD_PRELOAD shim for tests/fault/no_direct_io.sh: an open with O_DIRECT fails with EINVAL, as on a file
 * system that does not do direct reads (tmpfs before Linux 6.6, some FUSE and network file systems). Every
 * other open goes to libc. container/reader.cpp calls open directly; glibc's fortified headers may turn
 * that call into __open_2, and 64-bit offsets into open64, so all four names are wrapped. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>

typedef int (*open_fn)(const char*, int, ...);

/* EINVAL for O_DIRECT, else the real call `name` (looked up once in *real). */
static int refuse_or_call(open_fn* real, const char* name, const char* path, int flags, mode_t mode) {
  if (flags & O_DIRECT) {
    errno = EINVAL;
    return -1;
  }
  if (!*real) *real = (open_fn)dlsym(RTLD_NEXT, name);
  return (*real)(path, flags, mode);
}

static mode_t mode_of(int flags, va_list ap) {
  return (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE ? va_arg(ap, mode_t) : 0;
}

/* open and open64 alike: the mode argument exists only with O_CREAT or O_TMPFILE. */
#define WRAP_OPEN(fn)                                     \
  int fn(const char* path, int flags, ...) {              \
    static open_fn real;                                  \
    va_list ap;                                           \
    va_start(ap, flags);                                  \
    const mode_t mode = mode_of(flags, ap);               \
    va_end(ap);                                           \
    return refuse_or_call(&real, #fn, path, flags, mode); \
  }
WRAP_OPEN(open)
WRAP_OPEN(open64)

int __open_2(const char* path, int flags) {
  static open_fn real;
  return refuse_or_call(&real, "open", path, flags, 0);
}

int __open64_2(const char* path, int flags) {
  static open_fn real;
  return refuse_or_call(&real, "open64", path, flags, 0);
}
