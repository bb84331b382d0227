#include "deixis/store/merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "deixis/common/csv.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/utc.hpp"
#include "store_impl.hpp"

namespace deixis::store {

namespace fs = std::filesystem;

namespace {

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::string key_words(const TaskKey& k) {
  return fmt::format("experiment {}, environment {}, start {}, goal {}, set {}, sweep {}", k.experiment, k.environment,
                     k.start, k.goal, k.primitive_set, k.sweep_point);
}

}  // namespace

std::optional<std::string> result_difference(const TaskRecord& a, const TaskRecord& b) {
  auto str = [](const char* what, const std::string& x, const std::string& y) -> std::optional<std::string> {
    if (x == y) return std::nullopt;
    return fmt::format("{}: '{}' vs '{}'", what, x, y);
  };
  auto dbl = [](const std::string& what, double x, double y) -> std::optional<std::string> {
    if (same(x, y)) return std::nullopt;
    return fmt::format("{}: {} vs {}", what, num(x), num(y));
  };
  auto integer = [](const std::string& what, long long x, long long y) -> std::optional<std::string> {
    if (x == y) return std::nullopt;
    return fmt::format("{}: {} vs {}", what, x, y);
  };
  std::optional<std::string> d;
  if ((d = str("task id", a.task_id, b.task_id))) return d;
  if (!(a.key == b.key)) return fmt::format("identity: ({}) vs ({})", key_words(a.key), key_words(b.key));
  if ((d = str("status", std::string(to_string(a.status)), std::string(to_string(b.status))))) return d;
  if ((d = str("error", a.error, b.error))) return d;
  const auto &p = a.plan, &q = b.plan;
  if ((d = str("plan status", p.status, q.status))) return d;
  if ((d = str("plan detail", p.detail, q.detail))) return d;
  if ((d = str("plan commands", p.commands, q.commands))) return d;
  if ((d = str("plan words", p.words, q.words))) return d;
  if ((d = integer("plan command count", p.n_commands, q.n_commands))) return d;
  if ((d = dbl("plan reference length", p.reference_length_m, q.reference_length_m))) return d;
  if ((d = dbl("plan nominal path length", p.nominal_path_length_m, q.nominal_path_length_m))) return d;
  // The trusted-catalog figures that are results (candidates, rollouts and
  // their steps are costs, like expansions, and are not compared).
  if ((d = str("plan budget", p.budget, q.budget))) return d;
  if ((d = dbl("plan best distance", p.best_distance_m, q.best_distance_m))) return d;
  if ((d = integer("plan max commands", p.max_commands, q.max_commands))) return d;
  if ((d = integer("plan validation runs", p.validation_runs, q.validation_runs))) return d;
  if ((d = integer("plan validation successes", p.validation_successes, q.validation_successes))) return d;
  if ((d = dbl("plan success lower bound", p.success_lb, q.success_lb))) return d;
  if ((d = integer("plan accepted", p.accepted, q.accepted))) return d;
  if ((d = str("plan search", p.search, q.search))) return d;
  if (a.episodes.size() != b.episodes.size())
    return fmt::format("episode count: {} vs {}", a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    const auto &e = a.episodes[i], &f = b.episodes[i];
    const std::string at = fmt::format("episode {} ", e.repetition);
    if ((d = integer("episode repetition", e.repetition, f.repetition))) return d;
    if (e.seed != f.seed) return fmt::format("{}seed: {} vs {}", at, e.seed, f.seed);
    if ((d = integer(at + "success", e.success, f.success))) return d;
    if ((d = str("outcome", e.outcome, f.outcome))) return at + *d;
    if ((d = str("detail", e.detail, f.detail))) return at + *d;
    if ((d = integer(at + "commands issued", e.commands_issued, f.commands_issued))) return d;
    if ((d = integer(at + "commands completed", e.commands_completed, f.commands_completed))) return d;
    if ((d = dbl(at + "path length", e.path_length_m, f.path_length_m))) return d;
    if ((d = dbl(at + "reference length", e.reference_length_m, f.reference_length_m))) return d;
    if ((d = dbl(at + "spl", e.spl, f.spl))) return d;
    if ((d = dbl(at + "sim time", e.sim_time_s, f.sim_time_s))) return d;
    if ((d = dbl(at + "min clearance", e.min_clearance_m, f.min_clearance_m))) return d;
    if ((d = integer(at + "steps", static_cast<long long>(e.steps), static_cast<long long>(f.steps)))) return d;
    if ((d = dbl(at + "final x", e.final_x, f.final_x))) return d;
    if ((d = dbl(at + "final y", e.final_y, f.final_y))) return d;
    if ((d = integer(at + "failed command", e.failed_command, f.failed_command))) return d;
    if ((d = str("failed primitive", e.failed_primitive, f.failed_primitive))) return at + *d;
    if ((d = dbl(at + "failure x", e.failure_x, f.failure_x))) return d;
    if ((d = dbl(at + "failure y", e.failure_y, f.failure_y))) return d;
    if ((d = dbl(at + "goal distance", e.goal_distance_m, f.goal_distance_m))) return d;
  }
  return std::nullopt;
}

namespace {

// Everything of every input into `out`, in one transaction.
void merge_into(ResultStore& out, const std::vector<ResultStore>& ins, const std::vector<std::string>& names,
                const std::string& out_name, MergeStats& stats) {
  auto& im = MergeAccess::impl(out);
  Transaction tx(im, true);
  std::unordered_map<std::string, std::size_t> origin;  // task id -> input it came from in this merge
  for (std::size_t i = 0; i < ins.size(); ++i) {
    const auto& in = ins[i];
    for (const auto& e : in.environments()) {
      auto& s = im.st("INSERT OR IGNORE INTO environments (name, file_hash, yaml) VALUES (?1, ?2, ?3)");
      s.bind(1, e.name).bind(2, e.file_hash).bind(3, e.yaml).run();
      stats.environments_added += static_cast<std::size_t>(sqlite3_changes(im.db));
    }
    for (const auto& r : in.runs()) {
      auto& s = im.st(
          "INSERT INTO runs (started_utc, ended_utc, code_version, host, details_json, status, tasks_written) "
          "SELECT ?1, ?2, ?3, ?4, ?5, ?6, ?7 WHERE NOT EXISTS (SELECT 1 FROM runs WHERE started_utc = ?1 AND "
          "code_version = ?3 AND host = ?4 AND details_json = ?5)");
      s.bind(1, r.started_utc).bind(2, r.ended_utc).bind(3, r.code_version).bind(4, r.host);
      s.bind(5, r.details_json).bind(6, r.status).bind(7, r.tasks_written).run();
    }
    in.for_each_task(
        [&](const TaskRecord& t) {
          if (const auto existing = out.task(t.task_id)) {
            if (const auto why = result_difference(*existing, t)) {
              const auto o = origin.find(t.task_id);
              const std::string first = o != origin.end() ? names[o->second] : out_name + " (already there)";
              throw MergeConflict(fmt::format(
                  "task {} ({}) has different results in {} and {}: {}; refusing to merge (nothing written)",
                  t.task_id, key_words(t.key), first, names[i], *why));
            }
            ++stats.tasks_duplicate;
            return;
          }
          im.insert_task(t, t.attempts);
          origin.emplace(t.task_id, i);
          ++stats.tasks_added;
          stats.episodes_added += t.episodes.size();
        },
        {.episodes = true, .traces = true});
    for (const auto& [id, n] : in.unfinished_attempts()) {
      auto& s = im.st(
          "INSERT INTO attempts (task_id, attempts, last_started_utc) VALUES (?1, ?2, ?3) "
          "ON CONFLICT (task_id) DO UPDATE SET attempts = MAX(attempts, excluded.attempts)");
      s.bind(1, id).bind(2, n).bind(3, utc_now()).run();
    }
  }
  im.exec("DELETE FROM attempts WHERE task_id IN (SELECT task_id FROM tasks)", "merging");
  im.st("UPDATE experiment SET updated_utc = ?1 WHERE id = 1").bind(1, utc_now()).run();
  tx.commit();
}

}  // namespace

MergeStats merge_databases(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw bad_input("merge needs at least one input database");
  std::error_code ec;
  const bool out_exists = fs::exists(fs::symlink_status(out, ec));
  if (out_exists)
    for (const auto& in : inputs)
      if (fs::equivalent(out, in, ec))
        throw bad_input(fmt::format("{}: is both the output and an input", out));

  std::vector<ResultStore> ins;
  for (const auto& in : inputs) ins.push_back(ResultStore::open_read_only(in, /*verify=*/true));
  ExperimentMeta meta = ins.front().meta();
  for (std::size_t i = 1; i < ins.size(); ++i) {
    const auto& m = ins[i].meta();
    if (m.name != meta.name || m.config_hash != meta.config_hash)
      throw ExperimentMismatch(fmt::format(
          "{}: holds experiment '{}' (config {}), but {} holds '{}' (config {}); only shards of one experiment "
          "definition can be merged",
          inputs[i], m.name, m.config_hash, inputs.front(), meta.name, meta.config_hash));
    meta.created_utc = std::min(meta.created_utc, m.created_utc);
  }

  MergeStats stats;
  stats.inputs = inputs.size();
  if (out_exists) {
    ResultStore o = ResultStore::open(out, meta, /*force=*/false);  // refuses a foreign file or experiment
    merge_into(o, ins, inputs, out, stats);
    return stats;
  }
  // A new OUT is built under a temporary name so a failed merge leaves nothing.
  const std::string tmp = detail::temp_beside(out, "merging");
  detail::remove_db_files(tmp);
  try {
    meta.updated_utc = utc_now();
    ResultStore o = MergeAccess::create_at(tmp, meta, out);
    merge_into(o, ins, inputs, out, stats);
  } catch (...) {
    detail::remove_db_files(tmp);
    throw;
  }
  if (!detail::link_into_place(tmp, out))
    throw StoreError(fmt::format("{}: a file of that name appeared while merging; nothing written", out));
  stats.created = true;
  return stats;
}

}  // namespace deixis::store
