#pragma once
// The commands' JSON form, declared once: the store's plan_commands, the
// `episode --json` and `plan --json` outputs, and what the reports read back.
// [{"primitive": "approach", "landmark": "tv"},
//  {"primitive": "go_between", "landmark": "jamb_l", "landmarks": ["jamb_l", "jamb_r"]}]
// "landmark" is the first landmark (kept for readers of one-landmark plans);
// "landmarks" is written when there are more. Text form: sim/command.hpp.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/sim/command.hpp"

namespace deixis::format {

nlohmann::json to_json(const sim::Command& c);
nlohmann::json to_json(const std::vector<sim::Command>& cs);
// The stored form: to_json(cs), compact.
std::string commands_json(const std::vector<sim::Command>& cs);

// Reads an array whose items are objects as above (or "P:L" strings, the
// text form); nullopt, with *error set, for anything else.
std::optional<std::vector<sim::Command>> commands_from_json(const nlohmann::json& j, std::string* error = nullptr);
std::optional<std::vector<sim::Command>> parse_commands_json(std::string_view text, std::string* error = nullptr);

}  // namespace deixis::format
