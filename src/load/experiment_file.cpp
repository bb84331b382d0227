#include "deixis/load/experiment_file.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/generate/generate.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "yaml_reader.hpp"

namespace deixis::load {

using namespace detail;
namespace fs = std::filesystem;

namespace {

constexpr int kMaxRepetitions = 100000;
constexpr int kMaxTraces = 100;              // traces kept per task: they are big
constexpr std::size_t kMaxSweepPoints = 100000;
// Tasks of one experiment: the loader and `deixis run` hold them all in memory
// (about 200 bytes each); a 10 kB file could otherwise name billions.
constexpr double kMaxTasks = 1000000;
// Episodes of one experiment unless it says more (`max_episodes`): a sanity
// bound against a typo in repetitions or a sweep grid (10^11 were accepted).
constexpr long long kDefaultMaxEpisodes = 10000000;

std::string suggest(const std::string& word, const std::vector<std::string>& known) {
  if (auto hint = did_you_mean(word, known, std::max<size_t>(3, word.size() / 3)); !hint.empty()) return hint;
  if (known.empty() || known.size() > 30) return "";
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return fmt::format(" (known: {})", list);
}

std::optional<long long> int_in(Ctx& ctx, const YAML::Node& n, const std::string& path, long long lo, long long hi) {
  auto v = read_int(ctx, n, path);
  if (!v) return std::nullopt;
  if (*v < lo || *v > hi) {
    ctx.error(n, path, fmt::format("must be between {} and {}, got {}", lo, hi, *v));
    return std::nullopt;
  }
  return v;
}

// lo < v <= hi
std::optional<double> positive_up_to(Ctx& ctx, const YAML::Node& n, const std::string& path, double hi) {
  auto v = read_number(ctx, n, path);
  if (!v) return std::nullopt;
  if (!(*v > 0) || *v > hi) {
    ctx.error(n, path, fmt::format("must be > 0 and <= {}, got {}", hi, n.Scalar()));
    return std::nullopt;
  }
  return v;
}

// $.planner: the operator model's bounds, budgets and validation (docs/experiments.md).
void read_planner(Ctx& ctx, const YAML::Node& n, plan::Bounds& b) {
  MapReader p(ctx, n, "$.planner");
  if (auto x = p.get("max_commands", false)) {
    if (x->IsScalar() && x->Scalar() == "auto") b.max_commands_auto = true;
    else if (auto v = int_in(ctx, *x, "$.planner.max_commands", 1, 40)) b.max_commands = static_cast<int>(*v);
  }
  if (auto x = p.get("max_expansions", false))
    if (auto v = int_in(ctx, *x, "$.planner.max_expansions", 1, 100000000)) b.max_expansions = static_cast<std::uint64_t>(*v);
  if (auto x = p.get("max_plan_steps", false))
    if (auto v = int_in(ctx, *x, "$.planner.max_plan_steps", 1, 100000000000LL)) b.max_plan_steps = static_cast<std::uint64_t>(*v);
  if (auto x = p.get("max_candidates", false))
    if (auto v = int_in(ctx, *x, "$.planner.max_candidates", 1, 1000)) b.max_candidates = static_cast<int>(*v);
  // quantum_*: the older names of the place quantization.
  for (const char* key : {"dedup_xy_m", "quantum_xy_m"})
    if (auto x = p.get(key, false))
      if (auto v = positive_up_to(ctx, *x, fmt::format("$.planner.{}", key), 10.0)) b.dedup_xy = *v;
  for (const char* key : {"dedup_heading_deg", "quantum_heading_deg"})
    if (auto x = p.get(key, false))
      if (auto v = positive_up_to(ctx, *x, fmt::format("$.planner.{}", key), 180.0)) b.dedup_heading = deg2rad(*v);
  if (auto x = p.get("dedup_time_s", false))
    if (auto v = positive_up_to(ctx, *x, "$.planner.dedup_time_s", 60.0)) b.dedup_time = *v;
  if (auto x = p.get("max_gap_m", false))
    if (auto v = positive_up_to(ctx, *x, "$.planner.max_gap_m", 100.0)) b.max_gap = *v;
  if (auto x = p.get("validate", false))
    if (auto v = read_bool(ctx, *x, "$.planner.validate")) b.validate_noise = *v;
  if (auto x = p.get("validation_runs", false))
    if (auto v = int_in(ctx, *x, "$.planner.validation_runs", 1, 1000)) b.validation_runs = static_cast<int>(*v);
  if (auto x = p.get("min_success", false)) {
    if (auto v = read_number(ctx, *x, "$.planner.min_success")) {
      if (*v < 0 || *v > 1) ctx.error(*x, "$.planner.min_success", fmt::format("must be within [0, 1], not {}", *v));
      else b.min_success = *v;
    }
  }
  if (auto x = p.get("max_validated", false))
    if (auto v = int_in(ctx, *x, "$.planner.max_validated", 1, 10000)) b.max_validated = static_cast<int>(*v);
  if (auto x = p.get("fallback", false)) {
    const auto s = read_string(ctx, *x, "$.planner.fallback");
    if (s == "greedy") b.fallback = plan::Fallback::greedy;
    else if (s == "none") b.fallback = plan::Fallback::none;
    else if (s) ctx.error(*x, "$.planner.fallback", fmt::format("must be greedy or none, got '{}'", *s));
  }
  p.finish();
}

bool safe_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.' || s[0] == '-') return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

bool has_glob_chars(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

bool is_bare_name(const std::string& s) {
  if (s.find('/') != std::string::npos) return false;
  auto ends = [&](const char* suf) {
    const std::string x(suf);
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  };
  return !ends(".yaml") && !ends(".yml");
}

std::vector<std::string> stems_in(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") out.push_back(it->path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> glob_files(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) {
      std::error_code ec;
      if (fs::is_regular_file(g.gl_pathv[i], ec)) out.emplace_back(g.gl_pathv[i]);
    }
  globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

struct EnvEntry {
  std::string file;
  YAML::Node node;  // the list item that named it
  std::string path; // its key path
  std::optional<experiment::GeneratedEnvironment> gen;  // a family entry's environment (file: a display name)
};

constexpr long long kMaxFamilySeeds = 100000;  // environments one family entry may make

// Reads an experiment file one section at a time, in the order the checks
// need: the catalog and the robot first (everything else is checked against
// them), then the fixed parameters, the sweep and the variants, then the
// environments, validated for the largest robot radius those make.
class SpecReader {
 public:
  SpecReader(Ctx& ctx, const YAML::Node& root, const ExperimentOptions& opt, experiment::Spec& spec)
      : ctx(ctx), root(root), m(ctx, root, "$"), opt(opt), spec(spec) {}

  void read(const std::string& stem) {
    spec.catalog_dir = opt.catalog_dir;
    read_name(stem);
    read_catalog();
    read_robot();
    read_primitive_sets();
    read_counts();
    read_file_params();
    read_option_params();
    read_sweep();
    read_variants();
    resolve_environments(read_environment_files());
    read_pair_ids("starts", true, spec.starts);  // optional restriction of pairs
    read_pair_ids("goals", false, spec.goals);
    m.finish();
  }
  // The file's `max_episodes` (not part of the definition: raising it changes no result).
  long long max_episodes = kDefaultMaxEpisodes;

 private:
  void read_name(const std::string& stem);
  void read_catalog();
  void read_robot();
  void read_primitive_sets();
  void read_counts();          // repetitions, seed, traces, planner, episode
  void read_file_params();     // params: fixed overrides
  void read_option_params();   // ExperimentOptions::params, after the file's
  void read_sweep();           // a grid of values per parameter path
  void read_variants();        // explicit points (combinations a grid cannot express)
  std::vector<EnvEntry> read_environment_files();  // names, paths and globs
  void read_family(const YAML::Node& item, const std::string& ip, std::vector<EnvEntry>& out);  // {family: ...}
  void resolve_environments(const std::vector<EnvEntry>& files);
  void read_pair_ids(const std::string& key, bool starts, std::vector<std::string>& out);

  // Why a parameter path is unknown (with a hint), or "".
  std::string check_path(const std::string& path) const {
    if (!have_catalog) return "";
    auto why = experiment::check_override_path(spec.catalog, path);
    return why.empty() ? why : why + suggest(path, known_paths);
  }

  Ctx& ctx;
  const YAML::Node& root;
  MapReader m;
  const ExperimentOptions& opt;
  experiment::Spec& spec;

  std::string cat_file;                  // the catalog's primitives.yaml
  bool have_catalog = false, have_robot = false;
  bool base_ok = false;                  // both: overrides can be tried on them
  std::vector<std::string> known_paths;  // the catalog's parameter paths (hints)
  std::set<std::string> fixed;           // paths fixed by params (file or options)
  std::set<double> radii;                // m: every robot radius the experiment makes
};

void SpecReader::read_name(const std::string& stem) {
  spec.name = stem;
  if (auto n = m.get("name", false)) {
    if (auto s = read_string(ctx, *n, "$.name")) {
      if (!safe_name(*s))
        ctx.error(*n, "$.name",
                  fmt::format("'{}' is not a valid experiment name (letters, digits, '_', '-', '.'; it names result files)", *s));
      spec.name = *s;
    }
  } else if (!safe_name(stem)) {
    ctx.error(root, "$", fmt::format("the file name '{}' is not a valid experiment name: add a name: key", stem));
  }
  spec.description = string_field(m, "description", false).value_or("");
}

void SpecReader::read_catalog() {
  cat_file = opt.catalog_dir + "/primitives.yaml";
  auto cat = check_primitive_catalog_file(cat_file);
  for (auto& d : cat.problems) ctx.diagnostics().push_back(d);
  have_catalog = cat.catalog.has_value();
  if (have_catalog) {
    spec.catalog = std::move(*cat.catalog);
    spec.catalog_file_hash = file_hash_hex(cat_file);
  }
}

void SpecReader::read_robot() {
  spec.robot = "crisman1993";
  std::optional<YAML::Node> robot_node = m.get("robot", false);
  if (robot_node) {
    if (auto s = read_string(ctx, *robot_node, "$.robot")) spec.robot = *s;
    else robot_node.reset(), spec.robot.clear();
  }
  if (!spec.robot.empty()) {
    spec.robot_file = robot_path(spec.robot, opt.catalog_dir);
    std::error_code ec;
    if (!fs::is_regular_file(spec.robot_file, ec)) {
      const std::string msg =
          is_bare_name(spec.robot)
              ? fmt::format("no robot named '{}' ({} does not exist){}", spec.robot, spec.robot_file,
                            suggest(spec.robot, stems_in(opt.catalog_dir + "/robots")))
              : fmt::format("robot file '{}' does not exist", spec.robot_file);
      if (robot_node) ctx.error(*robot_node, "$.robot", msg);
      else ctx.error(root, "$.robot", msg);
    } else {
      auto r = check_robot_file(spec.robot_file);
      for (auto& d : r.problems) ctx.diagnostics().push_back(d);
      if (r.robot) {
        spec.robot_profile = *r.robot;
        spec.robot_file_hash = file_hash_hex(spec.robot_file);
        have_robot = true;
      }
    }
  }
  base_ok = have_catalog && have_robot;
}

void SpecReader::read_primitive_sets() {
  // --- primitive sets
  if (auto n = m.get("primitive_sets", true)) {
    if (auto list = read_string_list(ctx, *n, "$.primitive_sets")) {
      if (list->empty()) ctx.error(*n, "$.primitive_sets", "list at least one primitive set");
      std::vector<std::string> known;
      for (const auto& [k, v] : spec.catalog.sets) known.push_back(k);
      std::set<std::string> seen;
      for (size_t i = 0; i < list->size(); ++i) {
        const auto& s = (*list)[i];
        const std::string p = fmt::format("$.primitive_sets[{}]", i);
        if (!seen.insert(s).second) ctx.error((*n)[i], p, fmt::format("primitive set '{}' is listed twice", s));
        else if (have_catalog && !spec.catalog.find_set(s))
          ctx.error((*n)[i], p, fmt::format("no primitive set named '{}' in {}{}", s, cat_file, suggest(s, known)));
        spec.primitive_sets.push_back(s);
      }
    }
  }
}

void SpecReader::read_counts() {
  // --- counts and bounds
  if (auto n = m.get("repetitions", false))
    if (auto v = int_in(ctx, *n, "$.repetitions", 1, kMaxRepetitions)) spec.repetitions = static_cast<int>(*v);
  if (auto n = m.get("seed", false))
    if (auto v = int_in(ctx, *n, "$.seed", 0, 9000000000000000LL)) spec.seed = static_cast<std::uint64_t>(*v);
  if (auto n = m.get("max_episodes", false))
    if (auto v = int_in(ctx, *n, "$.max_episodes", 1, 1000000000000000LL)) max_episodes = *v;
  spec.traces = std::min(1, spec.repetitions);
  if (auto n = m.get("traces", false)) {
    const std::string word = n->IsScalar() ? n->Scalar() : "";
    if (word == "failures" || word == "all") {
      spec.trace_mode = word == "all" ? experiment::TraceMode::all : experiment::TraceMode::failures;
      if (word == "all" && spec.repetitions > kMaxTraces)
        ctx.error(*n, "$.traces", fmt::format("traces: all keeps {} traces per task, more than {}; give a number",
                                              spec.repetitions, kMaxTraces));
    } else if (word == "none") {
      spec.traces = 0;
    } else if (!word.empty() && !(std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-')) {
      ctx.error(*n, "$.traces",
                fmt::format("expected a number of repetitions or failures, all, none, got '{}'{}", word,
                            did_you_mean(word, {"failures", "all", "none"}, 4)));
    } else if (auto v = int_in(ctx, *n, "$.traces", 0, kMaxTraces)) {
      if (*v > spec.repetitions)
        ctx.error(*n, "$.traces", fmt::format("traces ({}) cannot exceed repetitions ({})", *v, spec.repetitions));
      spec.traces = static_cast<int>(*v);
    }
  }
  if (auto n = m.get("planner", false)) read_planner(ctx, *n, spec.planner);
  if (auto n = m.get("episode", false)) {
    MapReader p(ctx, *n, "$.episode");
    if (auto x = p.get("max_time_s", false))
      if (auto v = positive_up_to(ctx, *x, "$.episode.max_time_s", 86400.0)) spec.episode.max_time_s = *v;
    if (auto x = p.get("max_steps", false))
      if (auto v = int_in(ctx, *x, "$.episode.max_steps", 1, 1000000000)) spec.episode.max_steps = static_cast<std::uint64_t>(*v);
    p.finish();
  }
}

void SpecReader::read_file_params() {
  if (have_catalog) known_paths = experiment::known_paths(spec.catalog);
  if (auto n = m.get("params", false)) {
    MapReader p(ctx, *n, "$.params");
    for (const auto& [key, v] : p.entries()) {
      p.get(key, false);
      const std::string kp = "$.params." + key;
      if (auto why = check_path(key); !why.empty()) {
        ctx.error(v, kp, why);
        continue;
      }
      auto num = read_number(ctx, v, kp);
      if (!num) continue;
      if (base_ok) {
        try {
          experiment::apply_override(spec.robot_profile, spec.catalog, key, *num);
        } catch (const Error& e) {
          ctx.error(v, kp, e.what());
          continue;
        }
      }
      spec.params.emplace_back(key, *num);
      fixed.insert(key);
    }
    p.finish();
  }
}

void SpecReader::read_option_params() {
  for (const auto& [key, value] : opt.params) {
    if (auto why = check_path(key); !why.empty()) {
      ctx.diagnostics().push_back({opt.params_origin, 0, 0, key, why});
      continue;
    }
    if (base_ok) {
      try {
        experiment::apply_override(spec.robot_profile, spec.catalog, key, value);
      } catch (const Error& e) {
        ctx.diagnostics().push_back({opt.params_origin, 0, 0, key, e.what()});
        continue;
      }
    }
    spec.params.emplace_back(key, value);
    fixed.insert(key);
  }
}

void SpecReader::read_sweep() {
  if (have_robot) radii.insert(spec.robot_profile.radius);
  if (auto n = m.get("sweep", false)) {
    MapReader p(ctx, *n, "$.sweep");
    const auto entries = p.entries();
    if (p.ok() && entries.empty()) ctx.error(*n, "$.sweep", "the sweep is empty: give at least one parameter path with values, or remove sweep:");
    std::size_t points = 1;
    for (const auto& entry : entries) {
      const std::string& key = entry.first;  // not a structured binding: clang 14 cannot capture one
      const YAML::Node& v = entry.second;
      p.get(key, false);
      const std::string kp = "$.sweep." + key;
      if (auto why = check_path(key); !why.empty()) {
        ctx.error(v, kp, why);
        continue;
      }
      if (fixed.count(key)) {
        ctx.error(v, kp, fmt::format("'{}' is both swept and fixed (params: or {}): drop one", key, opt.params_origin));
        continue;
      }
      experiment::SweepAxis axis{key, {}};
      bool ok = true;
      if (!read_seq(ctx, v, kp, [&](const YAML::Node& item, const std::string& ip) {
        auto num = read_number(ctx, item, ip);
        if (!num) return void(ok = false);
        if (std::find(axis.values.begin(), axis.values.end(), *num) != axis.values.end()) {
          ctx.error(item, ip, fmt::format("value {} is listed twice", item.Scalar()));
          return void(ok = false);
        }
        if (base_ok) {
          robot::RobotProfile r = spec.robot_profile;  // a copy: validate the value alone
          primitives::Catalog c = spec.catalog;
          try {
            experiment::apply_override(r, c, key, *num);
          } catch (const Error& e) {
            ctx.error(item, ip, e.what());
            return void(ok = false);
          }
          if (key == "robot.radius") radii.insert(r.radius);
        }
        axis.values.push_back(*num);
      }))
        ok = false;
      if (!ok) continue;
      if (axis.values.empty()) {
        ctx.error(v, kp, "a swept parameter needs at least one value");
        continue;
      }
      points *= axis.values.size();
      if (points > kMaxSweepPoints) {
        ctx.error(v, kp, fmt::format("the sweep grid has more than {} points", kMaxSweepPoints));
        break;
      }
      spec.sweep.push_back(std::move(axis));
    }
    p.finish();
  }
}

void SpecReader::read_variants() {
  if (auto n = m.get("variants", false)) {
    std::set<std::string> swept;
    for (const auto& a : spec.sweep) swept.insert(a.path);
    std::vector<std::string> first_keys;
    std::set<std::vector<std::pair<std::string, double>>> seen;
    const bool ok = read_seq(ctx, *n, "$.variants", [&](const YAML::Node& item, const std::string& ip) {
      MapReader p(ctx, item, ip);
      if (!p.ok()) return;
      std::vector<std::pair<std::string, double>> point;
      std::vector<std::string> keys;
      bool good = true;
      robot::RobotProfile r = spec.robot_profile;  // a copy: validate the combination
      primitives::Catalog c = spec.catalog;
      for (const auto& [key, v] : p.entries()) {
        p.get(key, false);
        const std::string kp = ip + "." + key;
        keys.push_back(key);
        if (auto why = check_path(key); !why.empty()) {
          ctx.error(v, kp, why), good = false;
          continue;
        }
        if (fixed.count(key) || swept.count(key)) {
          ctx.error(v, kp, fmt::format("'{}' is also {}: drop one", key, fixed.count(key) ? "fixed" : "swept")), good = false;
          continue;
        }
        auto num = read_number(ctx, v, kp);
        if (!num) {
          good = false;
          continue;
        }
        if (base_ok) {
          try {
            experiment::apply_override(r, c, key, *num);
          } catch (const Error& e) {
            ctx.error(v, kp, e.what()), good = false;
            continue;
          }
        }
        point.emplace_back(key, *num);
      }
      if (keys.empty()) {
        ctx.error(item, ip, "a variant sets at least one parameter");
        return;
      }
      std::vector<std::string> sorted_keys = keys;
      std::sort(sorted_keys.begin(), sorted_keys.end());
      if (first_keys.empty()) first_keys = sorted_keys;
      else if (sorted_keys != first_keys) {
        std::string list;
        for (const auto& k : first_keys) list += (list.empty() ? "" : ", ") + k;
        ctx.error(item, ip, fmt::format("every variant must set the same parameters as the first ({})", list));
        return;
      }
      if (!good) return;
      auto canon = point;
      std::sort(canon.begin(), canon.end());
      if (!seen.insert(canon).second) {
        ctx.error(item, ip, "this variant repeats an earlier one");
        return;
      }
      if (base_ok) radii.insert(r.radius);
      spec.variants.push_back(std::move(point));
    });
    if (ok && n->size() == 0) ctx.error(*n, "$.variants", "an empty variants list: give at least one, or remove variants:");
  }
}

std::vector<EnvEntry> SpecReader::read_environment_files() {
  std::vector<EnvEntry> files;
  if (auto n = m.get("environments", true)) {
    std::set<std::string> seen_files;
    const auto known = stems_in(opt.environments_dir);
    bool ok = read_seq(ctx, *n, "$.environments", [&](const YAML::Node& item, const std::string& ip) {
      if (item.IsMap()) return read_family(item, ip, files);
      auto s = read_string(ctx, item, ip);
      if (!s) return;
      std::vector<std::string> matches;
      if (s->empty()) {
        ctx.error(item, ip, "empty environment name");
        return;
      } else if (has_glob_chars(*s)) {
        matches = glob_files(*s);
        if (matches.empty() && !opt.base_dir.empty() && fs::path(*s).is_relative())
          matches = glob_files((fs::path(opt.base_dir) / *s).string());
        if (matches.empty()) {
          ctx.error(item, ip, fmt::format("the glob '{}' matches no file (relative to {})", *s, fs::current_path().string()));
          return;
        }
      } else if (is_bare_name(*s)) {
        const std::string f = opt.environments_dir + "/" + *s + ".yaml";
        std::error_code ec;
        if (!fs::is_regular_file(f, ec)) {
          ctx.error(item, ip, fmt::format("no environment named '{}' ({} does not exist){}", *s, f, suggest(*s, known)));
          return;
        }
        matches.push_back(f);
      } else {
        std::error_code ec;
        std::string f = *s;
        if (!fs::is_regular_file(f, ec) && !opt.base_dir.empty() && fs::path(f).is_relative() &&
            fs::is_regular_file(fs::path(opt.base_dir) / f, ec))
          f = (fs::path(opt.base_dir) / f).string();
        if (!fs::is_regular_file(f, ec)) {
          ctx.error(item, ip, fmt::format("environment file '{}' does not exist", *s));
          return;
        }
        matches.push_back(f);
      }
      for (const auto& f : matches) {
        std::error_code ec;
        const std::string canon = fs::weakly_canonical(f, ec).string();
        if (!seen_files.insert(ec ? f : canon).second) continue;  // named twice (a name and a glob): once
        files.push_back({f, item, ip});
      }
    });
    if (ok && n->size() == 0) ctx.error(*n, "$.environments", "list at least one environment");
  }
  return files;
}

// {family: F, seeds: [A, B] | seeds: A | seed_list: [...], params: {K: V}, format: movingai|ros, cell_size_m: M}:
// one generated environment per seed (docs/generate.md), kept as the text `deixis generate` would write.
// Long (about 95 lines): one located check per key of the entry, then the generation.
void SpecReader::read_family(const YAML::Node& item, const std::string& ip, std::vector<EnvEntry>& out) {
  MapReader e(ctx, item, ip);
  std::string family;
  const generate::Family* fam = nullptr;
  if (auto f = e.get("family", true))
    if (auto s = read_string(ctx, *f, ip + ".family")) {
      family = *s;
      fam = generate::find_family(family);
      if (!fam) ctx.error(*f, ip + ".family", fmt::format("no family named '{}'{}", family, suggest(family, generate::family_names())));
    }
  std::vector<std::uint64_t> seeds;
  const auto range = e.get("seeds", false), list = e.get("seed_list", false);
  if (range && list) ctx.error(*list, ip + ".seed_list", "give seeds (a range [A, B] or one seed) or seed_list, not both");
  if (!range && !list) ctx.error(item, ip, "a family entry needs seeds: [A, B] (inclusive), seeds: A, or seed_list: [...]");
  auto seed_at = [&](const YAML::Node& n, const std::string& p) { return int_in(ctx, n, p, 0, 9000000000000000LL); };
  if (range && !list) {
    if (range->IsScalar()) {
      if (auto v = seed_at(*range, ip + ".seeds")) seeds.push_back(static_cast<std::uint64_t>(*v));
    } else if (range->IsSequence() && range->size() == 2) {
      auto a = seed_at((*range)[0], ip + ".seeds[0]"), b = seed_at((*range)[1], ip + ".seeds[1]");
      if (a && b) {
        if (*a > *b) ctx.error(*range, ip + ".seeds", fmt::format("a seed range [A, B] needs A <= B, got [{}, {}]", *a, *b));
        else if (*b - *a + 1 > kMaxFamilySeeds)
          ctx.error(*range, ip + ".seeds", fmt::format("at most {} seeds per entry, got {}", kMaxFamilySeeds, *b - *a + 1));
        else
          for (long long v = *a; v <= *b; ++v) seeds.push_back(static_cast<std::uint64_t>(v));
      }
    } else {
      ctx.error(*range, ip + ".seeds", fmt::format("expected an inclusive range [A, B] or one seed, got {} (a list of "
                                                   "seeds is seed_list)", describe_type(*range)));
    }
  }
  if (list) {
    std::set<std::uint64_t> seen;
    read_seq(ctx, *list, ip + ".seed_list", [&](const YAML::Node& n, const std::string& p) {
      if (auto v = seed_at(n, p)) {
        if (!seen.insert(static_cast<std::uint64_t>(*v)).second) ctx.error(n, p, fmt::format("seed {} is listed twice", *v));
        else seeds.push_back(static_cast<std::uint64_t>(*v));
      }
    });
  }
  std::vector<std::pair<std::string, double>> params;
  if (auto pn = e.get("params", false)) {
    MapReader pr(ctx, *pn, ip + ".params");
    for (const auto& [key, v] : pr.entries()) {
      pr.get(key, false);
      const std::string kp = ip + ".params." + key;
      auto num = read_number(ctx, v, kp);
      if (!num || !fam) continue;
      try {
        generate::resolve_params(*fam, {{key, *num}});
        params.emplace_back(key, *num);
      } catch (const Error& err) {
        std::vector<std::string> known;
        for (const auto& i : fam->params) known.push_back(i.name);
        const bool unknown = std::find(known.begin(), known.end(), key) == known.end();
        ctx.error(v, kp, unknown ? fmt::format("family {} has no parameter '{}'{}", fam->name, key, suggest(key, known))
                                 : std::string(err.what()));
      }
    }
    pr.finish();
  }
  std::string format;
  if (auto fn = e.get("format", false))
    if (auto s = read_string(ctx, *fn, ip + ".format")) {
      if (*s != "movingai" && *s != "ros") ctx.error(*fn, ip + ".format", fmt::format("format must be movingai or ros, got '{}'", *s));
      else format = *s;
    }
  double cell = 0;
  if (auto cn = e.get("cell_size_m", false)) {
    if (auto v = positive_up_to(ctx, *cn, ip + ".cell_size_m", 10.0)) cell = *v;
    if (!e.has("format")) ctx.error(*cn, ip + ".cell_size_m", "cell_size_m is for a format: (movingai or ros)");
  }
  if (!format.empty() && cell == 0) cell = 0.1;
  e.finish();
  if (!fam || ctx.failed()) return;
  for (const auto seed : seeds) {
    try {
      auto g = generate::generate(family, seed, params);
      if (!format.empty()) g = generate::through_format(g, format, cell);
      experiment::GeneratedEnvironment rec;
      rec.name = g.env.name;
      rec.family = g.family;
      rec.seed = g.seed;
      rec.version = g.version;
      rec.params.assign(g.params.begin(), g.params.end());
      rec.format = format;
      rec.cell_m = cell;
      rec.yaml = environment_yaml(g.env, generate::header_lines(g));
      out.push_back({fmt::format("{}.yaml (family {}, seed {})", rec.name, family, seed), item, ip, std::move(rec)});
    } catch (const Error& err) {
      ctx.error(item, ip, fmt::format("family {} seed {}: {}", family, seed, err.what()));
      return;
    }
  }
}

// Each environment checked for the experiment's robot (the largest radius).
void SpecReader::resolve_environments(const std::vector<EnvEntry>& files) {
  const double radius = radii.empty() ? world::ValidationOptions{}.robot_radius : *radii.rbegin();
  std::map<std::string, std::string> names;  // environment name -> file
  for (const auto& f : files) {
    auto check = [&](const world::ValidationOptions& vo) {
      return f.gen ? check_environment_text(f.gen->yaml, f.file, vo) : check_environment_file(f.file, vo);
    };
    auto c = check(world::ValidationOptions{radius});
    if (c.env && f.gen) c.env->file_hash = hex64(stable_hash(f.gen->yaml));  // as the written file's would be
    if (c.env && f.gen && names.count(c.env->name) && spec.generated_for(c.env->name) &&
        spec.generated_for(c.env->name)->yaml == f.gen->yaml)
      continue;  // the same environment named twice: once
    if (!c.env) {
      for (auto& d : c.problems) ctx.diagnostics().push_back(d);
      const bool nominal_ok = check(world::ValidationOptions{}).env.has_value();
      ctx.error(f.node, f.path,
                nominal_ok ? fmt::format("environment '{}' has no room for this experiment's robot (radius {} m): see above",
                                         f.file, radius)
                           : fmt::format("environment '{}' is invalid: see above", f.file));
      continue;
    }
    if (auto [it, fresh] = names.emplace(c.env->name, f.file); !fresh) {
      ctx.error(f.node, f.path,
                fmt::format("environment name '{}' of {} is also the name of {}", c.env->name, f.file, it->second));
      continue;
    }
    if (f.gen) spec.generated.push_back(*f.gen);
    spec.environments.push_back(std::move(*c.env));
  }
}

void SpecReader::read_pair_ids(const std::string& key, bool starts, std::vector<std::string>& out) {
  auto n = m.get(key, false);
  if (!n) return;
  auto list = read_string_list(ctx, *n, "$." + key);
  if (!list) return;
  if (list->empty()) ctx.error(*n, "$." + key, fmt::format("an empty {} list selects nothing: remove it to keep all", key));
  std::set<std::string> seen;
  for (size_t i = 0; i < list->size(); ++i) {
    const auto& id = (*list)[i];
    const std::string ip = fmt::format("$.{}[{}]", key, i);
    if (!seen.insert(id).second) {
      ctx.error((*n)[i], ip, fmt::format("'{}' is listed twice", id));
      continue;
    }
    std::vector<std::string> known;
    bool found = false;
    for (const auto& e : spec.environments) {
      if (starts) {
        for (const auto& s : e.starts) known.push_back(s.id), found = found || s.id == id;
      } else {
        for (const auto& g : e.goals) known.push_back(g.id), found = found || g.id == id;
      }
    }
    if (!found && !spec.environments.empty())
      ctx.error((*n)[i], ip, fmt::format("no environment of this experiment has a {} '{}'{}",
                                         starts ? "start" : "goal", id, suggest(id, known)));
    out.push_back(id);
  }
}

ExperimentCheck finish(Ctx& ctx, std::optional<YAML::Node> root, const std::string& stem, const std::string& file,
                       const ExperimentOptions& opt) {
  ExperimentCheck out;
  if (root) {
    experiment::Spec spec;
    spec.source_file = file;
    SpecReader reader(ctx, *root, opt, spec);
    reader.read(stem);
    const long long max_episodes = opt.max_episodes > 0 ? opt.max_episodes : reader.max_episodes;
    if (!ctx.failed()) {
      try {
        const auto points = experiment::sweep_points(spec);
        // Counted first (the filter of experiment::expand): expanding a sweep grid
        // times every start-goal pair could take all memory before failing.
        auto wanted = [](const std::vector<std::string>& only, const std::string& id) {
          return only.empty() || std::find(only.begin(), only.end(), id) != only.end();
        };
        double pairs = 0;
        for (const auto& env : spec.environments) {
          double s = 0, g = 0;
          for (const auto& x : env.starts) s += wanted(spec.starts, x.id);
          for (const auto& x : env.goals) g += wanted(spec.goals, x.id);
          pairs += s * g;
        }
        const double sets = static_cast<double>(spec.primitive_sets.size());
        const double count = static_cast<double>(points.size()) * pairs * sets;
        if (count > kMaxTasks) {
          ctx.error(*root, "$", fmt::format("the experiment expands to {:.0f} tasks ({} sweep points x {:.0f} start-goal "
                                            "pairs x {:.0f} primitive sets), more than {:.0f}: split it into several "
                                            "experiments", count, points.size(), pairs, sets, kMaxTasks));
        } else if (count * spec.repetitions > static_cast<double>(max_episodes)) {
          ctx.error(*root, "$", fmt::format("the experiment has {:.0f} episodes ({:.0f} tasks x {} repetitions), more "
                                            "than the bound of {}{}: set max_episodes higher in the experiment to run "
                                            "it anyway",
                                            count * spec.repetitions, count, spec.repetitions, max_episodes,
                                            opt.max_episodes > 0 ? " given with the command" : ""));
        } else if (experiment::expand(spec, points).empty()) {
          ctx.error(*root, "$", "the experiment expands to no tasks (no start-goal pairs)");
        }
      } catch (const std::exception& e) {
        ctx.error(*root, "$", e.what());
      }
    }
    if (!ctx.failed()) out.spec = std::move(spec);
  }
  out.problems = ctx.diagnostics();
  return out;
}

}  // namespace

ExperimentCheck check_experiment_text(const std::string& text, const std::string& display_name,
                                      const ExperimentOptions& opt) {
  Ctx ctx(display_name);
  auto root = parse_text(ctx, text);
  auto out = finish(ctx, root, fs::path(display_name).stem().string(), "", opt);
  if (out.spec) out.spec->file_hash = hex64(stable_hash(text));
  return out;
}

ExperimentCheck check_experiment_file(const std::string& path, const ExperimentOptions& opt) {
  Ctx ctx(path);
  auto root = parse_file(ctx, path);
  auto out = finish(ctx, root, fs::path(path).stem().string(), path, opt);
  if (out.spec) out.spec->file_hash = file_hash_hex(path);
  return out;
}

experiment::Spec load_experiment(const std::string& path, const ExperimentOptions& opt) {
  auto c = check_experiment_file(path, opt);
  if (!c.spec) throw InputError(std::move(c.problems));
  return std::move(*c.spec);
}

}  // namespace deixis::load
