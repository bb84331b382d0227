#pragma once
// A deictic command and its text form, declared once: the CLI's --commands,
// episode details, plans in words and the CSV's commands cell all use it.
// (The JSON form is format/commands_json.hpp: the engine has no JSON.)
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace deixis::sim {

// One deictic command: a primitive and the landmark(s) it refers to.
struct Command {
  std::string primitive;
  std::vector<std::string> landmarks;  // one, or two for go_between
  bool operator==(const Command&) const = default;
};

// List separators: ',' on the command line; ';' in a CSV cell, where a ','
// would need quoting.
inline constexpr char kCommandListSeparator = ',';
inline constexpr char kCsvCommandSeparator = ';';

std::string to_string(const Command& c);  // "approach:tv", "go_between:jamb_l+jamb_r"
// The commands joined by `separator` ("" for none).
std::string to_string(const std::vector<Command>& cs, char separator = kCommandListSeparator);
// Parses "P:L" or "P:L1+L2"; returns nullopt and sets *error on bad syntax.
std::optional<Command> parse_command(std::string_view text, std::string* error);
// Parses a list joined by `separator` (the inverse of to_string for a non-empty list).
std::optional<std::vector<Command>> parse_commands(std::string_view text, std::string* error,
                                                   char separator = kCommandListSeparator);

}  // namespace deixis::sim
