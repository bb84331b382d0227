#pragma once
#include <string>

namespace deixis::app {
// Writes to a temporary name beside the target and renames it into place, so
// a reader never sees a half-written file. Throws std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates `path` (it must not exist), writes `content` and flushes it to disk.
// On any failure removes what it created and throws std::runtime_error with
// the system's reason, naming `shown` (the file the user asked for).
void write_new_file(const std::string& path, const std::string& content, const std::string& shown);

// A file name without folders ("index.html", not "../x" or "a/b"): names
// joined to an output folder must stay inside it.
bool is_plain_file_name(const std::string& name);
}  // namespace deixis::app
