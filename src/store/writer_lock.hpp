#pragma once
// One writer per results database: `deixis run` (and `merge` into its output)
// holds an exclusive advisory lock (flock) on DB.lock beside the database for
// its whole life. A second writer is refused at once, with the holder's host,
// PID and start time, instead of interleaving its results with the first
// one's (or counting the first one's running tasks as crashed). The kernel
// drops the lock when the holder exits, even on SIGKILL, so a stale lock file
// never blocks. flock is not honoured by every network file system (older
// NFS): there, run one writer per database (docs/reliability.md).
#include <string>

namespace deixis::store {

class WriterLock {
 public:
  // Takes the lock for `db_path`; throws StoreError naming the holder when
  // another process has it, or when the lock file cannot be made.
  explicit WriterLock(const std::string& db_path);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  const std::string& path() const { return path_; }  // DB.lock

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace deixis::store
