#pragma once
// Reading helpers shared by the importers (private to the module).
#include <string>
#include <vector>

#include "deixis/mapimport/import.hpp"

namespace deixis::mapimport {

// Throws InputError with one located problem: FILE:LINE:COL: message.
[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message);
// The file's lines without their line ends (\n or \r\n); fails when unreadable or over 256 MiB.
std::vector<std::string> read_lines(const std::string& path);
std::string read_bytes(const std::string& path);
// (line, column), 1-based, of a byte offset.
std::pair<int, int> line_col(const std::string& text, size_t offset);
// A character as a message can show it.
std::string printable(char c);
// The file's stem, usable as an environment name.
std::string stem_name(const std::string& path);

// environment_from_grid named after the file, a map without a free cell reported against it.
Imported grid_environment(const Grid& g, const std::string& path);

}  // namespace deixis::mapimport
