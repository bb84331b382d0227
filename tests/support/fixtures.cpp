#include "support/fixtures.hpp"

#include "deixis/experiment/overrides.hpp"
#include "deixis/load/environment_file.hpp"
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

}  // namespace deixis::test
