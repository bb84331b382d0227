#pragma once
// Input files are read only when they are regular files: a FIFO would block
// the reader, /dev/zero or a device would never end. Every reader of a
// user-named file asks first, and says why it refused.
#include <string>

namespace deixis {

// "" when `path` is a regular file (symbolic links followed); else why not,
// in words ("is a FIFO (named pipe), not a regular file", "does not exist", ...).
std::string not_a_regular_file(const std::string& path);

}  // namespace deixis
