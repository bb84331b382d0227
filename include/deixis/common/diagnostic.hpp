#pragma once
// Located problems in user files: FILE:LINE:COL: $.key.path: message.
#include <stdexcept>
#include <string>
#include <vector>

namespace deixis {

struct Diagnostic {
  std::string file;     // path as the user gave it
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  std::string path;     // JSON-path-like key path, e.g. $.obstacles[2].polygon
  std::string message;  // what is wrong, and where useful what would be right

  std::string str() const;
};

using Diagnostics = std::vector<Diagnostic>;

// Thrown when a user file (or set of files) is invalid; carries every problem found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics problems);
  const Diagnostics& problems() const { return problems_; }

 private:
  Diagnostics problems_;
};

std::string join_lines(const Diagnostics& d);

}  // namespace deixis
