/* LD_PRELOAD write shim for the full-disk test without mount rights: writes to files under
 * $TALUS_SHIM_DIR succeed until $TALUS_SHIM_BUDGET bytes have gone there, then fail with
 * ENOSPC, as on a full disk (a short write first, as a real disk does at its last block). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long long used = 0;

/* How many of n bytes to fd may be written (0 and errno ENOSPC: none). */
static ssize_t allowed(int fd, size_t n) {
  const char* dir = getenv("TALUS_SHIM_DIR");
  const char* budget = getenv("TALUS_SHIM_BUDGET");
  if (!dir || !budget || fd <= 2) return (ssize_t)n;
  char link[64], path[PATH_MAX];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  ssize_t len = readlink(link, path, sizeof path - 1);
  if (len < 0) return (ssize_t)n;
  path[len] = '\0';
  if (strncmp(path, dir, strlen(dir)) != 0) return (ssize_t)n;
  long long left = atoll(budget) - used;
  if (left <= 0) {
    errno = ENOSPC;
    return 0;
  }
  if ((long long)n > left) n = (size_t)left;
  used += (long long)n;
  return (ssize_t)n;
}

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = dlsym(RTLD_NEXT, "write");
  ssize_t k = n ? allowed(fd, n) : 0;
  if (n && k == 0) return -1;
  return real(fd, buf, (size_t)k);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = dlsym(RTLD_NEXT, "pwrite");
  ssize_t k = n ? allowed(fd, n) : 0;
  if (n && k == 0) return -1;
  return real(fd, buf, (size_t)k, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) { return pwrite(fd, buf, n, off); }

ssize_t writev(int fd, const struct iovec* iov, int cnt) {
  static ssize_t (*real)(int, const struct iovec*, int);
  if (!real) real = dlsym(RTLD_NEXT, "writev");
  size_t n = 0;
  for (int i = 0; i < cnt; ++i) n += iov[i].iov_len;
  if (n && allowed(fd, n) < (ssize_t)n) {  /* all or nothing: simpler than splitting iovecs */
    errno = ENOSPC;
    return -1;
  }
  return real(fd, iov, cnt);
}
