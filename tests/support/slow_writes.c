// SPDX-License-Identifier: GPL-3.0-or-later
/* slow_writes.so — an LD_PRELOAD shim for tests/interruption.bats (test helper, not installed).
 *
 * fwrite to a file whose path contains $GLOSSA_SLOW_WRITES is cut into 64 KiB pieces with 5 ms
 * between them, so a test can be sure to kill a program while it writes (on a busy machine a
 * plain write of a few MB is over before the test can look). Everything else is untouched. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static int is_slow(FILE* stream) {
  const char* pattern = getenv("GLOSSA_SLOW_WRITES");
  if (!pattern || !*pattern) return 0;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fileno(stream));
  ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = 0;
  return strstr(path, pattern) != NULL;
}

size_t fwrite(const void* data, size_t size, size_t count, FILE* stream) {
  static size_t (*real)(const void*, size_t, size_t, FILE*);
  if (!real) {
    void* sym = dlsym(RTLD_NEXT, "fwrite");
    memcpy(&real, &sym, sizeof real);  // ISO C has no cast from an object to a function pointer
  }
  if (size != 1 || !is_slow(stream)) return real(data, size, count, stream);
  const char* p = data;
  size_t done = 0;
  while (done < count) {
    size_t piece = count - done < 65536 ? count - done : 65536;
    size_t w = real(p + done, 1, piece, stream);
    fflush(stream);
    done += w;
    if (w < piece) break;
    struct timespec pause = {0, 5000000};
    nanosleep(&pause, NULL);
  }
  return done;
}
