/* LD_PRELOAD shim for tests/fault/no_module.sh: dlopen of a file whose name ends in $PVTC_REFUSE_MODULE
 * fails, as for a module that was not installed or whose libraries are missing; every other dlopen goes to
 * the dynamic loader. dlerror() then says what the shim did. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

typedef void* (*dlopen_fn)(const char*, int);
typedef char* (*dlerror_fn)(void);

static int refused; /* the last dlopen was refused: dlerror() reports it once */

static int ends_with(const char* s, const char* tail) {
  const size_t n = strlen(s), m = strlen(tail);
  return m > 0 && n >= m && strcmp(s + n - m, tail) == 0;
}

void* dlopen(const char* file, int mode) {
  static dlopen_fn real;
  const char* refuse = getenv("PVTC_REFUSE_MODULE");
  if (file && refuse && ends_with(file, refuse)) {
    refused = 1;
    return NULL;
  }
  if (!real) real = (dlopen_fn)dlsym(RTLD_NEXT, "dlopen");
  return real(file, mode);
}

char* dlerror(void) {
  static dlerror_fn real;
  static char message[] = "refused by the test's LD_PRELOAD shim (no_module.c)";
  if (refused) {
    refused = 0;
    return message;
  }
  if (!real) real = (dlerror_fn)dlsym(RTLD_NEXT, "dlerror");
  return real();
}
