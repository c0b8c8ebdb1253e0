// A disk that fills up, for the tests: loaded with LD_PRELOAD, it lets the process write
// HF_DISK_BYTES_LEFT bytes in all to files under HF_DISK_DIR (only those whose path contains
// HF_DISK_FILES, when it is set), then fails every further write there with ENOSPC, as a full
// file system does. Writes elsewhere (the terminal, other folders) go through untouched. Without
// HF_DISK_BYTES_LEFT and HF_DISK_DIR it changes nothing.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

static long long bytes_left = -1;
static const char* dir;
static size_t dir_length;
static const char* files;

static void read_environment(void) {
  static int done;
  if (done) return;
  done = 1;
  const char* left = getenv("HF_DISK_BYTES_LEFT");
  dir = getenv("HF_DISK_DIR");
  files = getenv("HF_DISK_FILES");
  if (left && dir && *dir) {
    bytes_left = atoll(left);
    dir_length = strlen(dir);
  }
}

static int on_the_full_disk(int fd) {
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  return strncmp(path, dir, dir_length) == 0 && (!files || strstr(path, files));
}

// 1: the write may go ahead; 0: the disk is full (errno set).
static int room_for(int fd, size_t n) {
  read_environment();
  if (bytes_left < 0 || !on_the_full_disk(fd)) return 1;
  if ((long long)n > bytes_left) {
    bytes_left = 0;
    errno = ENOSPC;
    return 0;
  }
  bytes_left -= (long long)n;
  return 1;
}

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  return room_for(fd, n) ? real(fd, buf, n) : -1;
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t at) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  return room_for(fd, n) ? real(fd, buf, n, at) : -1;
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off64_t at) {
  static ssize_t (*real)(int, const void*, size_t, off64_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off64_t))dlsym(RTLD_NEXT, "pwrite64");
  return room_for(fd, n) ? real(fd, buf, n, at) : -1;
}
