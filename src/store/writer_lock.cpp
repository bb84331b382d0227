#include "deixis/store/writer_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "deixis/common/version.hpp"
#include "deixis/store/result_store.hpp"
#include "deixis/common/utc.hpp"

namespace deixis::store {

namespace {

std::string read_holder(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "another process";
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "another process" : s;
}

}  // namespace

WriterLock::WriterLock(const std::string& db_path) : path_(db_path + ".lock") {
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      // A missing or read-only folder holds no database this process could
      // write either: the store refuses it with its own message, naming the database.
      if (errno == ENOENT || errno == ENOTDIR || errno == EROFS || errno == EACCES || errno == EPERM) return;
      throw StoreError(fmt::format("{}: cannot create its writer lock file {}: {}", db_path, path_, std::strerror(errno)));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = err == EWOULDBLOCK ? read_holder(fd_) : "";
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw StoreError(fmt::format(
            "{}: another deixis is writing this database ({}); refusing to write beside it (wait for it, stop it, or "
            "choose another database)",
            db_path, holder));
      throw StoreError(fmt::format("{}: cannot lock {}: {}", db_path, path_, std::strerror(err)));
    }
    // The holder before us removes the file as it lets go: the lock counts
    // only if it is on the file the path names now.
    struct stat mine {}, named {};
    if (::fstat(fd_, &mine) == 0 && ::stat(path_.c_str(), &named) == 0 && mine.st_ino == named.st_ino &&
        mine.st_dev == named.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
    if (attempt >= 8) throw StoreError(fmt::format("{}: cannot lock {}: it keeps being replaced", db_path, path_));
  }
  // Who holds it, for the refusal a second writer prints.
  const std::string me = fmt::format("pid {} on {}, since {}", ::getpid(), host_name(), utc_now());
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t w = ::pwrite(fd_, me.data(), me.size(), 0);
    (void)w;  // the lock holds without the note
  }
}

WriterLock::~WriterLock() {
  if (fd_ < 0) return;
  // Removed while still held (a waiting opener then finds its file replaced
  // and tries again), so nothing is left beside the database.
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace deixis::store
