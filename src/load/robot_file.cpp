#include "deixis/load/robot_file.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "deixis/common/error.hpp"
#include "yaml_reader.hpp"

namespace deixis::load {

using namespace detail;

namespace {

std::string suggest(const std::string& path) {
  std::vector<std::string> known;
  for (const auto& p : robot::params()) known.push_back(p.path);
  return did_you_mean(path, known, 4);
}

// Walks nested maps; every leaf is a numeric parameter at its dotted path,
// except the few string-valued keys handled here.
void read_tree(Ctx& ctx, const YAML::Node& n, const std::string& dotted, const std::string& ypath,
               robot::RobotProfile& r) {
  MapReader m(ctx, n, ypath);
  if (!m.ok()) return;
  for (const auto& [key, value] : m.entries()) {
    const std::string dp = dotted.empty() ? key : dotted + "." + key;
    const std::string yp = ypath + "." + key;
    m.get(key, false);
    ctx.remember(yp, value);
    if (dp == "name" || dp == "description") {
      if (auto s = read_string(ctx, value, yp)) (dp == "name" ? r.name : r.description) = *s;
    } else if (dp == "joint_model") {
      auto s = read_string(ctx, value, yp);
      if (s == "first_order") r.joint_model = robot::JointModel::first_order;
      else if (s == "critically_damped") r.joint_model = robot::JointModel::critically_damped;
      else if (s) ctx.error(value, yp, fmt::format("joint_model must be first_order or critically_damped, got '{}'", *s));
    } else if (dp == "sonar.model") {
      auto s = read_string(ctx, value, yp);
      if (s == "exact") r.sonar.model = robot::SonarModel::exact;
      else if (s == "corners") r.sonar.model = robot::SonarModel::corners;
      else if (s) ctx.error(value, yp, fmt::format("sonar.model must be exact or corners, got '{}'", *s));
    } else if (value.IsMap()) {
      read_tree(ctx, value, dp, yp, r);
    } else if (robot::has_param(dp)) {
      if (auto v = read_number(ctx, value, yp)) {
        try {
          robot::set_param(r, dp, *v);
        } catch (const Error& e) {
          ctx.error(value, yp, e.what());
        }
      }
    } else {
      ctx.error(value, yp, fmt::format("unknown robot parameter '{}'{}", dp, suggest(dp)));
    }
  }
}

RobotCheck finish(Ctx& ctx, std::optional<YAML::Node> root, const std::string& stem) {
  RobotCheck out;
  if (root) {
    robot::RobotProfile r = robot::crisman1993();
    r.name = stem;
    r.description.clear();
    read_tree(ctx, *root, "", "$", r);
    for (const auto& [path, msg] : robot::check(r)) ctx.error(ctx.lookup("$." + path), "$." + path, msg);
    if (!ctx.failed()) out.robot = r;
  }
  out.problems = ctx.diagnostics();
  return out;
}

}  // namespace

RobotCheck check_robot_text(const std::string& text, const std::string& display_name) {
  Ctx ctx(display_name);
  auto root = parse_text(ctx, text);
  return finish(ctx, root, std::filesystem::path(display_name).stem().string());
}

RobotCheck check_robot_file(const std::string& path) {
  Ctx ctx(path);
  auto root = parse_file(ctx, path);
  return finish(ctx, root, std::filesystem::path(path).stem().string());
}

robot::RobotProfile load_robot(const std::string& path) {
  auto c = check_robot_file(path);
  if (!c.robot) throw InputError(std::move(c.problems));
  return *c.robot;
}

std::string robot_path(const std::string& name_or_path, const std::string& catalog_dir) {
  if (name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml"))
    return name_or_path;
  return catalog_dir + "/robots/" + name_or_path + ".yaml";
}

}  // namespace deixis::load
