#include "deixis/load/any_file.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "deixis/common/files.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"

namespace deixis::load {

const char* to_string(FileKind k) {
  switch (k) {
    case FileKind::environment: return "environment";
    case FileKind::robot: return "robot";
    case FileKind::primitive_catalog: return "primitive catalog";
    case FileKind::experiment: return "experiment";
  }
  return "unknown";
}

namespace {
// Top-level keys by a cheap line scan (no YAML parse: the real loader reports problems).
std::set<std::string> top_level_keys(const std::string& path) {
  std::set<std::string> keys;
  if (!not_a_regular_file(path).empty()) return keys;  // the loader reports why
  std::ifstream in(path);
  std::string line;
  for (int n = 0; n < 4000 && std::getline(in, line); ++n) {
    if (line.empty() || line[0] == ' ' || line[0] == '#' || line[0] == '-' || line[0] == '\t') continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos) keys.insert(line.substr(0, colon));
  }
  return keys;
}
}  // namespace

FileKind detect_kind(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string parent = p.parent_path().filename().string();
  if (parent == "robots") return FileKind::robot;
  if (p.filename() == "primitives.yaml") return FileKind::primitive_catalog;
  if (parent == "experiments") return FileKind::experiment;
  const auto k = top_level_keys(path);
  if (k.count("boundary")) return FileKind::environment;
  if (k.count("primitive_sets")) return FileKind::experiment;
  if (k.count("sets") && k.count("primitives")) return FileKind::primitive_catalog;
  if (k.count("joints") || k.count("sonar") || k.count("mediator")) return FileKind::robot;
  return FileKind::environment;
}

AnyCheck check_any_file(const std::string& path, const std::string& catalog_dir, const std::string& environments_dir) {
  AnyCheck out;
  out.kind = detect_kind(path);
  switch (out.kind) {
    case FileKind::environment: {
      auto c = check_environment_file(path);
      out.problems = std::move(c.problems);
      if (c.env) {
        const auto& e = *c.env;
        out.ok = true;
        out.name = e.name;
        out.summary = fmt::format("{} walls, {} obstacles, {} landmarks, {} starts, {} goals", e.wall_count(),
                                  e.obstacles.size(), e.landmarks.size(), e.starts.size(), e.goals.size());
      }
      break;
    }
    case FileKind::robot: {
      auto c = check_robot_file(path);
      out.problems = std::move(c.problems);
      if (c.robot) {
        out.ok = true;
        out.name = c.robot->name;
        out.summary = fmt::format("radius {} m, max speed {} m/s, {} sonars", c.robot->radius, c.robot->max_speed,
                                  c.robot->sonar.count);
      }
      break;
    }
    case FileKind::primitive_catalog: {
      auto c = check_primitive_catalog_file(path);
      out.problems = std::move(c.problems);
      if (c.catalog) {
        out.ok = true;
        out.name = std::filesystem::path(path).stem().string();
        out.summary = fmt::format("{} primitives, {} sets", c.catalog->primitives.size(), c.catalog->sets.size());
      }
      break;
    }
    case FileKind::experiment: {
      ExperimentOptions opt;
      opt.catalog_dir = catalog_dir;
      opt.environments_dir = environments_dir;
      auto c = check_experiment_file(path, opt);
      out.problems = std::move(c.problems);
      if (c.spec) {
        out.ok = true;
        out.name = c.spec->name;
        out.summary = fmt::format("{} environments, {} primitive sets, {} repetitions", c.spec->environments.size(),
                                  c.spec->primitive_sets.size(), c.spec->repetitions);
      }
      break;
    }
  }
  return out;
}

}  // namespace deixis::load
