#pragma once
#include <string>

namespace deixis::app {
// Writes to a temporary name beside the target and renames it into place, so
// a reader never sees a half-written file. Throws std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& content);
}  // namespace deixis::app
