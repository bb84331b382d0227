#include "deixis/experiment/overrides.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/error.hpp"

namespace deixis::experiment {

void apply_override(robot::RobotProfile& r, primitives::Catalog& c, const std::string& path, double value) {
  if (path.rfind("robot.", 0) == 0) return robot::set_param(r, path.substr(6), value);
  if (path.rfind("primitives.", 0) == 0) return primitives::set_param(c, path.substr(11), value);
  throw bad_input(
      fmt::format("unknown parameter path '{}' (paths start with robot. or primitives.)", path));
}

std::string check_override_path(const primitives::Catalog& c, const std::string& path) {
  if (path.rfind("robot.", 0) == 0) {
    if (robot::has_param(path.substr(6))) return "";
    return fmt::format("unknown robot parameter '{}'", path);
  }
  if (path.rfind("primitives.", 0) == 0) {
    if (primitives::has_param(c, path.substr(11))) return "";
    return fmt::format("unknown primitive parameter '{}'", path);
  }
  return fmt::format("unknown parameter path '{}' (paths start with robot. or primitives.)", path);
}

std::pair<std::string, double> parse_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= text.size())
    throw bad_input(fmt::format("'{}' is not KEY=VALUE", text));
  const std::string key = text.substr(0, eq), val = text.substr(eq + 1);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(val.c_str(), &end);
  if (end != val.c_str() + val.size() || !std::isfinite(v) || errno == ERANGE)
    throw bad_input(fmt::format("'{}': value '{}' is not a finite number", key, val));
  return {key, v};
}

std::vector<std::string> known_paths(const primitives::Catalog& c) {
  std::vector<std::string> out;
  for (const auto& p : robot::params()) out.push_back("robot." + p.path);
  for (const auto& [name, e] : c.primitives)
    for (const auto& k : e.impl->keys()) out.push_back("primitives." + name + "." + k);
  return out;
}

}  // namespace deixis::experiment
