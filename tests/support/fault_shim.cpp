// LD_PRELOAD shim for the crash-consistency tests (tests/app/crash_consistency_test.cpp):
// counts the calls that change the file system (write, pwrite, fsync,
// fdatasync, ftruncate, rename*, unlink*, link*, mkdir, rmdir, open* that
// creates or truncates) over all threads of the process, in one sequence,
// and SIGKILLs the process at the N-th, before it happens.
//   DEIXIS_FAULT_KILL_AT=N  kill at the N-th call (1-based)
//   DEIXIS_FAULT_COUNT=FILE write the number of calls to FILE at exit
// Chosen over strace's inject=...:when=N, whose counter is per system call
// and per thread: run writes from several threads, and "the N-th write-class
// call of the process" is what walks every write in turn. Calls made inside
// libc itself (stdio) and memory-mapped writes (SQLite's -shm) are not seen:
// neither is a file-system call a kill could interrupt half-way.
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

std::atomic<long> g_calls{0};
long g_kill_at = [] {
  const char* v = std::getenv("DEIXIS_FAULT_KILL_AT");
  return v ? std::atol(v) : 0L;
}();

void hit() {
  const long n = g_calls.fetch_add(1) + 1;
  if (g_kill_at > 0 && n == g_kill_at) {
    ::syscall(SYS_kill, ::getpid(), SIGKILL);
    for (;;) ::pause();
  }
}

// Writes to the process's stdout/stderr or to pipes are not file-system writes.
void hit_fd(int fd) {
  if (fd <= 2) return;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && !S_ISREG(st.st_mode)) return;
  hit();
}

bool creates(int flags) { return (flags & (O_CREAT | O_TRUNC)) != 0; }

template <class F>
F next(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

struct Report {
  ~Report() {
    const char* path = std::getenv("DEIXIS_FAULT_COUNT");
    if (!path) return;
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%ld\n", g_calls.load());
    const long fd = ::syscall(SYS_openat, AT_FDCWD, path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return;
    ::syscall(SYS_write, fd, buf, n);
    ::syscall(SYS_close, fd);
  }
} g_report;

}  // namespace

extern "C" {

ssize_t write(int fd, const void* b, size_t n) {
  static auto f = next<ssize_t (*)(int, const void*, size_t)>("write");
  hit_fd(fd);
  return f(fd, b, n);
}
ssize_t pwrite(int fd, const void* b, size_t n, off_t o) {
  static auto f = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  hit_fd(fd);
  return f(fd, b, n, o);
}
ssize_t pwrite64(int fd, const void* b, size_t n, off64_t o) {
  static auto f = next<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  hit_fd(fd);
  return f(fd, b, n, o);
}
ssize_t writev(int fd, const struct iovec* v, int n) {
  static auto f = next<ssize_t (*)(int, const struct iovec*, int)>("writev");
  hit_fd(fd);
  return f(fd, v, n);
}
int fsync(int fd) {
  static auto f = next<int (*)(int)>("fsync");
  hit();
  return f(fd);
}
int fdatasync(int fd) {
  static auto f = next<int (*)(int)>("fdatasync");
  hit();
  return f(fd);
}
int ftruncate(int fd, off_t n) {
  static auto f = next<int (*)(int, off_t)>("ftruncate");
  hit();
  return f(fd, n);
}
int ftruncate64(int fd, off64_t n) {
  static auto f = next<int (*)(int, off64_t)>("ftruncate64");
  hit();
  return f(fd, n);
}
int rename(const char* a, const char* b) {
  static auto f = next<int (*)(const char*, const char*)>("rename");
  hit();
  return f(a, b);
}
int renameat(int d1, const char* a, int d2, const char* b) {
  static auto f = next<int (*)(int, const char*, int, const char*)>("renameat");
  hit();
  return f(d1, a, d2, b);
}
int renameat2(int d1, const char* a, int d2, const char* b, unsigned flags) {
  static auto f = next<int (*)(int, const char*, int, const char*, unsigned)>("renameat2");
  hit();
  return f(d1, a, d2, b, flags);
}
int unlink(const char* p) {
  static auto f = next<int (*)(const char*)>("unlink");
  hit();
  return f(p);
}
int unlinkat(int d, const char* p, int flags) {
  static auto f = next<int (*)(int, const char*, int)>("unlinkat");
  hit();
  return f(d, p, flags);
}
int link(const char* a, const char* b) {
  static auto f = next<int (*)(const char*, const char*)>("link");
  hit();
  return f(a, b);
}
int linkat(int d1, const char* a, int d2, const char* b, int flags) {
  static auto f = next<int (*)(int, const char*, int, const char*, int)>("linkat");
  hit();
  return f(d1, a, d2, b, flags);
}
int mkdir(const char* p, mode_t m) {
  static auto f = next<int (*)(const char*, mode_t)>("mkdir");
  hit();
  return f(p, m);
}
int rmdir(const char* p) {
  static auto f = next<int (*)(const char*)>("rmdir");
  hit();
  return f(p);
}

// The mode argument exists only with O_CREAT or O_TMPFILE (which includes O_DIRECTORY's bit).
#define DEIXIS_OPEN_MODE(flags)        \
  mode_t mode = 0;                     \
  if (((flags) & O_CREAT) || ((flags) & O_TMPFILE) == O_TMPFILE) { \
    va_list ap;                        \
    va_start(ap, flags);               \
    mode = va_arg(ap, mode_t);         \
    va_end(ap);                        \
  }

int open(const char* p, int flags, ...) {
  static auto f = next<int (*)(const char*, int, ...)>("open");
  DEIXIS_OPEN_MODE(flags)
  if (creates(flags)) hit();
  return f(p, flags, mode);
}
int open64(const char* p, int flags, ...) {
  static auto f = next<int (*)(const char*, int, ...)>("open64");
  DEIXIS_OPEN_MODE(flags)
  if (creates(flags)) hit();
  return f(p, flags, mode);
}
int openat(int d, const char* p, int flags, ...) {
  static auto f = next<int (*)(int, const char*, int, ...)>("openat");
  DEIXIS_OPEN_MODE(flags)
  if (creates(flags)) hit();
  return f(d, p, flags, mode);
}
int openat64(int d, const char* p, int flags, ...) {
  static auto f = next<int (*)(int, const char*, int, ...)>("openat64");
  DEIXIS_OPEN_MODE(flags)
  if (creates(flags)) hit();
  return f(d, p, flags, mode);
}
int creat(const char* p, mode_t m) {
  static auto f = next<int (*)(const char*, mode_t)>("creat");
  hit();
  return f(p, m);
}

}  // extern "C"
