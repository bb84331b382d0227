#include "deixis/experiment/tasks.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/error.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/experiment/overrides.hpp"

namespace deixis::experiment {

std::vector<SweepPoint> sweep_points(const Spec& spec) {
  std::vector<SweepPoint> out;
  for (const auto& v : spec.variants) out.push_back({v, ""});
  if (out.empty()) out.resize(1);
  for (const auto& axis : spec.sweep) {
    std::vector<SweepPoint> next;
    next.reserve(out.size() * axis.values.size());
    for (const auto& p : out)
      for (double v : axis.values) {
        SweepPoint q = p;
        q.values.emplace_back(axis.path, v);
        next.push_back(std::move(q));
      }
    out = std::move(next);
  }
  for (auto& p : out) {
    nlohmann::json j = nlohmann::json::object();  // std::map underneath: keys sorted
    for (const auto& [k, v] : p.values) j[k] = v;
    p.json = j.dump();
  }
  return out;
}

void apply_point(const SweepPoint& p, robot::RobotProfile& r, primitives::Catalog& c) {
  for (const auto& [k, v] : p.values) apply_override(r, c, k, v);
}

std::uint64_t task_hash(std::uint64_t seed, const std::string& environment, const std::string& env_hash,
                        const std::string& start, const std::string& goal, const std::string& primitive_set,
                        const std::string& sweep_point_json) {
  StableHasher h;
  h.add(std::string_view("deixis.task.v1")).add(seed).add(environment).add(env_hash).add(start).add(goal)
      .add(primitive_set).add(sweep_point_json);
  return h.digest();
}

std::uint64_t pair_hash(std::uint64_t seed, const std::string& environment, const std::string& env_hash,
                        const std::string& start, const std::string& goal, const std::string& sweep_point_json) {
  StableHasher h;
  h.add(std::string_view("deixis.pair.v1")).add(seed).add(environment).add(env_hash).add(start).add(goal)
      .add(sweep_point_json);
  return h.digest();
}

std::uint64_t repetition_seed(const std::string& task_id, int repetition) {
  StableHasher h;
  h.add(task_id).add(static_cast<std::uint64_t>(repetition));
  return h.digest();
}

bool in_shard(const Task& t, int k, int n) {
  if (!experiment::is_shard(k, n)) throw contract_violation(fmt::format("bad shard {}/{}", k, n));
  return t.hash % static_cast<std::uint64_t>(n) == static_cast<std::uint64_t>(k);
}

std::vector<Task> expand(const Spec& spec, const std::vector<SweepPoint>& points) {
  auto wanted = [](const std::vector<std::string>& only, const std::string& id) {
    if (only.empty()) return true;
    for (const auto& o : only)
      if (o == id) return true;
    return false;
  };
  std::vector<Task> out;
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t e = 0; e < spec.environments.size(); ++e) {
    const auto& env = spec.environments[e];
    for (std::size_t p = 0; p < points.size(); ++p)
      for (const auto& s : env.starts) {
        if (!wanted(spec.starts, s.id)) continue;
        for (const auto& g : env.goals) {
          if (!wanted(spec.goals, g.id)) continue;
          for (const auto& set : spec.primitive_sets) {
            Task t;
            t.hash = task_hash(spec.seed, env.name, env.file_hash, s.id, g.id, set, points[p].json);
            t.id = hex64(t.hash);
            t.pair_hash = pair_hash(spec.seed, env.name, env.file_hash, s.id, g.id, points[p].json);
            t.pair_id = hex64(t.pair_hash);
            t.env = e;
            t.point = p;
            t.start = s.id;
            t.goal = g.id;
            t.primitive_set = set;
            if (!seen.insert(t.hash).second)
              throw std::logic_error(fmt::format("task id {} occurs twice ({}: {} -> {}, {}, {})", t.id, env.name,
                                                 s.id, g.id, set, points[p].json));
            out.push_back(std::move(t));
          }
        }
      }
  }
  return out;
}

namespace {
const char* joint_model_name(robot::JointModel m) {
  return m == robot::JointModel::first_order ? "first_order" : "critically_damped";
}
const char* sonar_model_name(robot::SonarModel m) { return m == robot::SonarModel::exact ? "exact" : "corners"; }
}  // namespace

// Long (about 80 lines): one flat list of every field that decides a result,
// written in one place so that none is left out of the hash.
std::string config_json(const Spec& spec) {
  using nlohmann::json;
  json j;
  j["format"] = "deixis.experiment.v1";
  j["name"] = spec.name;
  j["seed"] = spec.seed;
  j["repetitions"] = spec.repetitions;
  // A count as before (older configs keep their hash); a policy by its name.
  if (spec.trace_mode == TraceMode::first) j["traces"] = spec.traces;
  else j["traces"] = spec.trace_mode == TraceMode::failures ? "failures" : "all";
  // Listing order does not change any task, so it does not change the config.
  auto& envs = j["environments"] = json::object();
  for (const auto& e : spec.environments) envs[e.name] = e.file_hash;
  // Generated environments: what made them (absent for experiments of files only, so their configs stay as they were).
  if (!spec.generated.empty()) {
    auto& gen = j["generated"] = json::object();
    for (const auto& g : spec.generated) {
      json params = json::object();
      for (const auto& [k, v] : g.params) params[k] = v;
      gen[g.name] = {{"family", g.family}, {"seed", g.seed}, {"version", g.version}, {"params", params},
                     {"format", g.format}, {"cell_m", g.cell_m}};
    }
  }
  auto& sets = j["primitive_sets"] = json::object();
  for (const auto& s : spec.primitive_sets) {
    const auto* prims = spec.catalog.find_set(s);
    sets[s] = prims ? json(*prims) : json::array();
  }
  json robot;
  robot["name"] = spec.robot_profile.name;
  robot["file_hash"] = spec.robot_file_hash;
  robot["joint_model"] = joint_model_name(spec.robot_profile.joint_model);
  robot["sonar_model"] = sonar_model_name(spec.robot_profile.sonar.model);
  auto& rp = robot["params"] = json::object();
  for (const auto& p : robot::params()) rp[p.path] = robot::get_param(spec.robot_profile, p.path);
  j["robot"] = robot;
  json cat;
  cat["file_hash"] = spec.catalog_file_hash;
  auto& cp = cat["params"] = json::object();
  for (const auto& [name, e] : spec.catalog.primitives)
    for (const auto& k : e.impl->keys()) cp[name + "." + k] = primitives::get_param(spec.catalog, name + "." + k);
  j["catalog"] = cat;
  const auto& b = spec.planner;
  j["planner"] = {{"max_commands", b.max_commands},
                  {"max_commands_auto", b.max_commands_auto},
                  {"max_expansions", b.max_expansions},
                  {"max_plan_steps", b.max_plan_steps},
                  {"max_candidates", b.max_candidates},
                  {"dedup_xy", b.dedup_xy},
                  {"dedup_heading", b.dedup_heading},
                  {"dedup_time", b.dedup_time},
                  {"max_gap", b.max_gap},
                  {"validate_noise", b.validate_noise},
                  {"validation_runs", b.validation_runs},
                  {"min_success", b.min_success},
                  {"max_validated", b.max_validated},
                  {"fallback", plan::to_string(b.fallback)},
                  {"planner_version", 3}};
  j["episode"] = {{"max_time_s", spec.episode.max_time_s}, {"max_steps", spec.episode.max_steps}};
  auto& params = j["params"] = json::object();
  for (const auto& [k, v] : spec.params) params[k] = v;
  auto& sweep = j["sweep"] = json::object();
  for (const auto& a : spec.sweep) {
    auto v = a.values;
    std::sort(v.begin(), v.end());
    sweep[a.path] = v;
  }
  auto& variants = j["variants"] = json::array();
  for (const auto& v : spec.variants) {
    json o = json::object();
    for (const auto& [k, x] : v) o[k] = x;
    variants.push_back(o);
  }
  std::sort(variants.begin(), variants.end());
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  j["starts"] = sorted(spec.starts);
  j["goals"] = sorted(spec.goals);
  return j.dump();
}

std::string config_hash(const std::string& json) { return hex64(stable_hash(json)); }

}  // namespace deixis::experiment
