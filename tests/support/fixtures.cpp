#include "support/fixtures.hpp"

#include "deixis/experiment/overrides.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

std::string resolve(const std::string& path) { return !path.empty() && path[0] == '/' ? path : source_path(path); }

}  // namespace

world::Environment environment(const std::string& path) { return load::load_environment(resolve(path)); }

robot::RobotProfile robot_profile(const std::string& path) { return load::load_robot(resolve(path)); }

primitives::Catalog primitive_catalog(const std::string& path) { return load::load_primitive_catalog(resolve(path)); }

void apply_overrides(robot::RobotProfile& robot, primitives::Catalog& catalog, const Overrides& overrides) {
  for (const auto& [k, v] : overrides) experiment::apply_override(robot, catalog, k, v);
}

std::string environment_text(const world::Environment& env, const std::vector<std::string>& header) {
  return load::environment_yaml(env, header);
}

std::optional<world::Environment> read_environment_text(const std::string& text, const std::string& name,
                                                        std::string* problems) {
  auto c = load::check_environment_text(text, name);
  if (problems) {
    problems->clear();
    for (const auto& d : c.problems) *problems += d.str() + "\n";
  }
  return std::move(c.env);
}

}  // namespace deixis::test
