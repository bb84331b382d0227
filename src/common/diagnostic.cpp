#include "deixis/common/diagnostic.hpp"

#include <fmt/format.h>

namespace deixis {

std::string Diagnostic::str() const {
  std::string loc = file;
  if (line > 0) loc += fmt::format(":{}:{}", line, column > 0 ? column : 1);
  if (path.empty()) return fmt::format("{}: {}", loc, message);
  return fmt::format("{}: {}: {}", loc, path, message);
}

std::string join_lines(const Diagnostics& d) {
  std::string out;
  for (const auto& p : d) {
    if (!out.empty()) out += '\n';
    out += p.str();
  }
  return out;
}

InputError::InputError(Diagnostics problems)
    : std::runtime_error(join_lines(problems)), problems_(std::move(problems)) {}

}  // namespace deixis
