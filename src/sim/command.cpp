#include "deixis/sim/command.hpp"

#include <fmt/format.h>

namespace deixis::sim {

std::string to_string(const Command& c) {
  std::string s = c.primitive + ":";
  for (size_t i = 0; i < c.landmarks.size(); ++i) s += (i ? "+" : "") + c.landmarks[i];
  return s;
}

std::string to_string(const std::vector<Command>& cs, char separator) {
  std::string out;
  for (size_t i = 0; i < cs.size(); ++i) {
    if (i) out += separator;
    out += to_string(cs[i]);
  }
  return out;
}

std::optional<Command> parse_command(std::string_view text, std::string* error) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 >= text.size()) {
    if (error) *error = fmt::format("'{}' is not PRIMITIVE:LANDMARK (e.g. approach:tv)", text);
    return std::nullopt;
  }
  Command c;
  c.primitive = std::string(text.substr(0, colon));
  std::string_view rest = text.substr(colon + 1);
  while (true) {
    const auto plus = rest.find('+');
    std::string_view part = rest.substr(0, plus);
    if (part.empty()) {
      if (error) *error = fmt::format("'{}' has an empty landmark name", text);
      return std::nullopt;
    }
    c.landmarks.emplace_back(part);
    if (plus == std::string_view::npos) break;
    rest = rest.substr(plus + 1);
  }
  return c;
}

std::optional<std::vector<Command>> parse_commands(std::string_view text, std::string* error, char separator) {
  std::vector<Command> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    const auto sep = text.find(separator, pos);
    auto c = parse_command(text.substr(pos, sep == std::string_view::npos ? std::string_view::npos : sep - pos), error);
    if (!c) return std::nullopt;
    out.push_back(std::move(*c));
    if (sep == std::string_view::npos) break;
    pos = sep + 1;
  }
  return out;
}

}  // namespace deixis::sim
