#include "deixis/format/commands_json.hpp"

namespace deixis::format {

nlohmann::json to_json(const sim::Command& c) {
  nlohmann::json o{{"primitive", c.primitive}, {"landmark", c.landmarks.empty() ? "" : c.landmarks.front()}};
  if (c.landmarks.size() > 1) o["landmarks"] = c.landmarks;
  return o;
}

nlohmann::json to_json(const std::vector<sim::Command>& cs) {
  auto j = nlohmann::json::array();
  for (const auto& c : cs) j.push_back(to_json(c));
  return j;
}

std::string commands_json(const std::vector<sim::Command>& cs) { return to_json(cs).dump(); }

std::optional<std::vector<sim::Command>> commands_from_json(const nlohmann::json& j, std::string* error) {
  const auto fail = [&](std::string why) -> std::optional<std::vector<sim::Command>> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  if (!j.is_array()) return fail("commands are not a JSON array");
  std::vector<sim::Command> out;
  for (const auto& c : j) {
    if (c.is_string()) {
      auto cmd = sim::parse_command(c.get<std::string>(), error);
      if (!cmd) return std::nullopt;
      out.push_back(std::move(*cmd));
      continue;
    }
    if (!c.is_object() || !c.contains("primitive") || !c["primitive"].is_string())
      return fail("a command is not an object with a \"primitive\" string");
    sim::Command cmd{c["primitive"].get<std::string>(), {}};
    // "landmarks" when present; else "landmark" (empty: none). Non-strings are skipped.
    if (c.contains("landmarks") && c["landmarks"].is_array()) {
      for (const auto& l : c["landmarks"])
        if (l.is_string()) cmd.landmarks.push_back(l.get<std::string>());
    } else if (c.contains("landmark") && c["landmark"].is_string() && !c["landmark"].get<std::string>().empty()) {
      cmd.landmarks.push_back(c["landmark"].get<std::string>());
    }
    out.push_back(std::move(cmd));
  }
  return out;
}

std::optional<std::vector<sim::Command>> parse_commands_json(std::string_view text, std::string* error) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
  return commands_from_json(j, error);
}

}  // namespace deixis::format
