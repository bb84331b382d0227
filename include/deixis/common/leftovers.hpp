#pragma once
// Hidden temporaries that a killed process left beside a file it was
// writing (`.NAME.KIND.PID`, with SQLite's -wal/-shm/-journal after it, or a
// staging folder): the next writer of NAME removes those whose process is gone.
#include <string>
#include <vector>

namespace deixis {

// Removes `.BASE.KIND.PID` and `.BASE.KIND.PID-wal|-shm|-journal` in `dir`
// for each KIND, files or folders, when PID is this process or no process
// (kill(pid, 0) fails with ESRCH). A live PID is kept: on a shared file
// system it may be another host's writer (the name records no host).
// Returns the paths removed.
std::vector<std::string> remove_stale_temporaries(const std::string& dir, const std::string& base,
                                                  const std::vector<std::string>& kinds);

}  // namespace deixis
