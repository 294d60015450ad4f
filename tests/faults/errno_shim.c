/* LD_PRELOAD shim for an output folder that cannot be written, without mount rights or a
 * non-root user: under $TALUS_SHIM_DIR every open for writing, file creation, mkdir, rename
 * and unlink fails with errno $TALUS_SHIM_ERRNO (30 EROFS: a read-only file system; 13
 * EACCES: permission denied, which root would otherwise bypass). Reads pass unless
 * $TALUS_SHIM_READS is 1. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

/* The errno to fail with when path is under the shim's folder, else 0. Relative paths are
 * taken from the working directory. */
static int refused(const char* path) {
  const char* dir = getenv("TALUS_SHIM_DIR");
  const char* err = getenv("TALUS_SHIM_ERRNO");
  if (!dir || !err || !path) return 0;
  char full[4096];
  if (path[0] != '/') {
    char cwd[2048];
    if (!getcwd(cwd, sizeof cwd)) return 0;
    snprintf(full, sizeof full, "%s/%s", cwd, path);
    path = full;
  }
  return strncmp(path, dir, strlen(dir)) == 0 ? atoi(err) : 0;
}

/* $TALUS_SHIM_READS=1: reads are refused too (an unreadable file, for root as well). */
static int reads_refused(void) { return getenv("TALUS_SHIM_READS") && atoi(getenv("TALUS_SHIM_READS")); }
static int writing(int flags) { return reads_refused() || (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC)) != 0; }
static int writing_mode(const char* mode) { return reads_refused() || strpbrk(mode, "wa+") != NULL; }

typedef int (*open_f)(const char*, int, ...);
typedef int (*openat_f)(int, const char*, int, ...);
typedef int (*creat_f)(const char*, mode_t);
typedef FILE* (*fopen_f)(const char*, const char*);
typedef int (*mkdir_f)(const char*, mode_t);
typedef int (*rename_f)(const char*, const char*);
typedef int (*unlink_f)(const char*);
#define REAL(name, type) \
  static type real_##name; \
  if (!real_##name) real_##name = (type)dlsym(RTLD_NEXT, #name)

#define FAIL_IF(cond, path, ret) \
  do { \
    int e_ = (cond) ? refused(path) : 0; \
    if (e_) { \
      errno = e_; \
      return ret; \
    } \
  } while (0)

static mode_t mode_arg(int flags, va_list ap) { return (flags & O_CREAT) ? (mode_t)va_arg(ap, int) : 0; }

/* open and open64: one body, the real function looked up by name. */
static int shim_open(const char* name, const char* path, int flags, va_list ap) {
  open_f real = (open_f)dlsym(RTLD_NEXT, name);
  mode_t m = mode_arg(flags, ap);
  FAIL_IF(writing(flags), path, -1);
  return real(path, flags, m);
}

int open(const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  int r = shim_open("open", path, flags, ap);
  va_end(ap);
  return r;
}

int open64(const char* path, int flags, ...) {
  va_list ap;
  va_start(ap, flags);
  int r = shim_open("open64", path, flags, ap);
  va_end(ap);
  return r;
}

int openat(int dirfd, const char* path, int flags, ...) {
  REAL(openat, openat_f);
  va_list ap;
  va_start(ap, flags);
  mode_t m = mode_arg(flags, ap);
  va_end(ap);
  FAIL_IF(writing(flags) && (path[0] == '/' || dirfd == AT_FDCWD), path, -1);
  return real_openat(dirfd, path, flags, m);
}

int creat(const char* path, mode_t m) {
  REAL(creat, creat_f);
  FAIL_IF(1, path, -1);
  return real_creat(path, m);
}

FILE* fopen(const char* path, const char* mode) {
  REAL(fopen, fopen_f);
  FAIL_IF(writing_mode(mode), path, NULL);
  return real_fopen(path, mode);
}

FILE* fopen64(const char* path, const char* mode) {
  REAL(fopen64, fopen_f);
  FAIL_IF(writing_mode(mode), path, NULL);
  return real_fopen64(path, mode);
}

int mkdir(const char* path, mode_t m) {
  REAL(mkdir, mkdir_f);
  FAIL_IF(1, path, -1);
  return real_mkdir(path, m);
}

int rename(const char* from, const char* to) {
  REAL(rename, rename_f);
  FAIL_IF(1, to, -1);
  FAIL_IF(1, from, -1);
  return real_rename(from, to);
}

int unlink(const char* path) {
  REAL(unlink, unlink_f);
  FAIL_IF(1, path, -1);
  return real_unlink(path);
}
