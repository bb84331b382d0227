#pragma once
// One writer per results database: `deixis run` (and `merge` into its output)
// holds an exclusive advisory lock (flock) on DB.lock beside the database for
// its whole life. A second writer is refused at once, with the holder's host,
// PID and start time, instead of interleaving its results with the first
// one's (or counting the first one's running tasks as crashed). The holder
// removes the file as it lets go; after a SIGKILL the kernel drops the lock
// and the file left behind never blocks. flock is not honoured by every
// network file system (older NFS): there, run one writer per database
// (docs/reliability.md).
#include <string>

namespace deixis::store {

class WriterLock {
 public:
  // Takes the lock for `db_path`; throws StoreError naming the holder when
  // another process has it. Takes none where no database could be written
  // (a missing or read-only folder): the store refuses those itself.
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
