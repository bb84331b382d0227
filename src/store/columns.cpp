// The tasks and episodes columns, each declared once; every SQL text that
// names them is generated here (docs/results-store.md lists them).
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "store_impl.hpp"

namespace deixis::store::detail {

namespace {

// Counts are never negative and fit their field: a value that does not is
// refused (read_task / load_episodes name its table and column).
std::uint64_t u64(std::int64_t v) {
  if (v < 0) throw std::out_of_range("a count below 0");
  return static_cast<std::uint64_t>(v);
}
bool flag(std::int64_t v) {
  if (v != 0 && v != 1) throw std::out_of_range("not 0 or 1");
  return v == 1;
}
int i32(std::int64_t v) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::out_of_range("does not fit a 32-bit integer");
  return static_cast<int>(v);
}

#define DEIXIS_EXECUTED_FAILURE "outcome IN ('missed_goal', 'collision', 'target_lost', 'stuck', 'timeout')"
constexpr const char* kOldFailureX = "CASE WHEN " DEIXIS_EXECUTED_FAILURE " THEN final_x END";
constexpr const char* kOldFailureY = "CASE WHEN " DEIXIS_EXECUTED_FAILURE " THEN final_y END";
#undef DEIXIS_EXECUTED_FAILURE

// The order is the table's column order (appending keeps older files readable).
const TaskColumn kTaskColumns[] = {
    {"task_id", "TEXT PRIMARY KEY", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.task_id); },
     [](const Stmt& s, int c, TaskRecord& t) { t.task_id = s.text(c); }},
    {"experiment", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.experiment); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.experiment = s.text(c); }},
    {"environment", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.environment); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.environment = s.text(c); }},
    {"env_hash", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.env_hash); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.env_hash = s.text(c); }},
    {"start_id", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.start); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.start = s.text(c); }},
    {"goal_id", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.goal); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.goal = s.text(c); }},
    {"primitive_set", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.primitive_set); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.primitive_set = s.text(c); }},
    {"sweep_point", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.key.sweep_point); },
     [](const Stmt& s, int c, TaskRecord& t) { t.key.sweep_point = s.text(c); }},
    {"status", "TEXT NOT NULL CHECK (status IN ('done', 'error', 'crashed'))", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, to_string(t.status)); },
     [](const Stmt& s, int c, TaskRecord& t) {
       const auto st = parse_task_status(s.text(c));
       if (!st) throw std::invalid_argument("not done, error or crashed");
       t.status = *st;
     }},
    {"error", "TEXT NOT NULL", 1, nullptr,  //
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.error); },
     [](const Stmt& s, int c, TaskRecord& t) { t.error = s.text(c); }},
    {"attempts", "INTEGER NOT NULL", 1, nullptr,  // the larger of the record's and the started count
     [](Stmt& s, int i, const TaskRecord&, int attempts) { s.bind(i, attempts); },
     [](const Stmt& s, int c, TaskRecord& t) { t.attempts = i32(s.integer(c)); }},
    {"plan_status", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.status); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.status = s.text(c); }},
    {"plan_detail", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.detail); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.detail = s.text(c); }},
    {"plan_commands", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.commands); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.commands = s.text(c); }},
    {"plan_words", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.words); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.words = s.text(c); }},
    {"plan_n_commands", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.n_commands); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.n_commands = i32(s.integer(c)); }},
    {"reference_length_m", "REAL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.reference_length_m); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.reference_length_m = s.real(c); }},
    {"nominal_path_length_m", "REAL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.nominal_path_length_m); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.nominal_path_length_m = s.real(c); }},
    {"plan_expansions", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.expansions); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.expansions = u64(s.integer(c)); }},
    {"plan_sim_steps", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.sim_steps); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.sim_steps = u64(s.integer(c)); }},
    {"plan_cache_hits", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.cache_hits); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.cache_hits = u64(s.integer(c)); }},
    {"plan_cache_misses", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.cache_misses); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.cache_misses = u64(s.integer(c)); }},
    {"plan_wall_s", "REAL", 1, nullptr,
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.plan_wall_s); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.plan_wall_s = s.real(c); }},
    {"wall_s", "REAL", 1, nullptr,  //
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.wall_s); },
     [](const Stmt& s, int c, TaskRecord& t) { t.wall_s = s.real(c); }},
    // Schema 2: the trusted catalog. Old files read as PlanInfo's defaults.
    {"plan_budget", "TEXT NOT NULL DEFAULT ''", 2, "''",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.budget); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.budget = s.text(c); }},
    {"plan_best_distance_m", "REAL", 2, "-1",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.best_distance_m); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.best_distance_m = s.real(c); }},
    {"plan_max_commands", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.max_commands); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.max_commands = i32(s.integer(c)); }},
    {"plan_candidates", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.candidates); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.candidates = i32(s.integer(c)); }},
    {"plan_rollouts", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.rollouts); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.rollouts = u64(s.integer(c)); }},
    {"plan_rollout_steps", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind_u64(i, t.plan.rollout_steps); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.rollout_steps = u64(s.integer(c)); }},
    {"plan_validation_runs", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.validation_runs); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.validation_runs = i32(s.integer(c)); }},
    {"plan_validation_successes", "INTEGER NOT NULL DEFAULT 0", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.validation_successes); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.validation_successes = i32(s.integer(c)); }},
    {"plan_success_lb", "REAL", 2, "-1",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.success_lb); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.success_lb = s.real(c); }},
    {"plan_accepted", "INTEGER NOT NULL DEFAULT 0 CHECK (plan_accepted IN (0, 1))", 2, "0",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.accepted); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.accepted = flag(s.integer(c)); }},
    {"plan_search", "TEXT NOT NULL DEFAULT '' CHECK (plan_search IN ('', 'fewest_commands', 'greedy'))", 4, "''",
     [](Stmt& s, int i, const TaskRecord& t, int) { s.bind(i, t.plan.search); },
     [](const Stmt& s, int c, TaskRecord& t) { t.plan.search = s.text(c); }},
};

const EpisodeColumn kEpisodeColumns[] = {
    {"task_id", "TEXT NOT NULL REFERENCES tasks (task_id) ON DELETE CASCADE", 1, nullptr,
     [](Stmt& s, int i, const std::string& id, const EpisodeRow&) { s.bind(i, id); },
     [](const Stmt&, int, EpisodeRow&) {}},
    {"repetition", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.repetition); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.repetition = i32(s.integer(c)); }},
    {"seed", "TEXT NOT NULL", 1, nullptr,  // decimal: seeds use all 64 bits, SQLite integers are signed
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, std::to_string(e.seed)); },
     [](const Stmt& s, int c, EpisodeRow& e) {
       const std::string t = s.text(c);
       if (t.empty() || t.size() > 20 || t.find_first_not_of("0123456789") != std::string::npos)
         throw std::invalid_argument("not a decimal seed");
       e.seed = std::stoull(t);  // throws std::out_of_range above 2^64 - 1
     }},
    {"success", "INTEGER NOT NULL CHECK (success IN (0, 1))", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.success); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.success = flag(s.integer(c)); }},
    {"outcome", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.outcome); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.outcome = s.text(c); }},
    {"detail", "TEXT NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.detail); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.detail = s.text(c); }},
    {"commands_issued", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.commands_issued); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.commands_issued = i32(s.integer(c)); }},
    {"commands_completed", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.commands_completed); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.commands_completed = i32(s.integer(c)); }},
    {"path_length_m", "REAL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.path_length_m); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.path_length_m = s.real(c); }},
    {"reference_length_m", "REAL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.reference_length_m); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.reference_length_m = s.real(c); }},
    {"spl", "REAL", 1, nullptr,  //
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.spl); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.spl = s.real(c); }},
    {"sim_time_s", "REAL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.sim_time_s); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.sim_time_s = s.real(c); }},
    {"min_clearance_m", "REAL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.min_clearance_m); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.min_clearance_m = s.real(c); }},
    {"steps", "INTEGER NOT NULL", 1, nullptr,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind_u64(i, e.steps); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.steps = u64(s.integer(c)); }},
    {"final_x", "REAL", 1, nullptr,  //
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.final_x); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.final_x = s.real(c); }},
    {"final_y", "REAL", 1, nullptr,  //
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.final_y); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.final_y = s.real(c); }},
    // Schema 3: structured failures. An older file's executed failure ended
    // where it failed, so its failure point is its final position.
    {"failed_command", "INTEGER NOT NULL DEFAULT -1", 3, "-1",
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.failed_command); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.failed_command = i32(s.integer(c)); }},
    {"failed_primitive", "TEXT NOT NULL DEFAULT ''", 3, "''",
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.failed_primitive); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.failed_primitive = s.text(c); }},
    {"failure_x", "REAL", 3, kOldFailureX,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.failure_x); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.failure_x = s.real(c); }},
    {"failure_y", "REAL", 3, kOldFailureY,
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.failure_y); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.failure_y = s.real(c); }},
    {"goal_distance_m", "REAL", 3, "NULL",
     [](Stmt& s, int i, const std::string&, const EpisodeRow& e) { s.bind(i, e.goal_distance_m); },
     [](const Stmt& s, int c, EpisodeRow& e) { e.goal_distance_m = s.real(c); }},
};

template <class Col>
std::string create_sql(const char* table, std::span<const Col> cols, const char* tail) {
  std::string s = fmt::format("CREATE TABLE {} (", table);
  for (std::size_t i = 0; i < cols.size(); ++i) s += fmt::format("{}\n  {} {}", i ? "," : "", cols[i].name, cols[i].decl);
  if (tail) s += fmt::format(",\n  {}", tail);
  return s + ") WITHOUT ROWID;\n";
}

template <class Col>
std::string insert_sql(const char* table, std::span<const Col> cols) {
  std::string names, values;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    names += fmt::format("{}{}", i ? ", " : "", cols[i].name);
    values += fmt::format("{}?{}", i ? ", " : "", i + 1);
  }
  return fmt::format("INSERT INTO {} ({}) VALUES ({})", table, names, values);
}

// The column list as a file of `schema` has it: a newer column becomes its old value.
template <class Col>
std::string select_list(std::span<const Col> cols, int schema) {
  std::string s;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    s += i ? ", " : "";
    s += cols[i].since <= schema ? std::string(cols[i].name) : fmt::format("{} AS {}", cols[i].old_value, cols[i].name);
  }
  return s;
}

// Generated statements per (kind, schema), kept for the life of the process.
const char* cached(int kind, int schema, std::string (*make)(int)) {
  static std::mutex m;
  static std::map<std::pair<int, int>, std::string> texts;
  std::lock_guard lock(m);
  auto [it, fresh] = texts.try_emplace({kind, schema});
  if (fresh) it->second = make(schema);
  return it->second.c_str();
}

constexpr const char* kTasksTail = nullptr;  // table constraints after the columns
constexpr const char* kEpisodesTail = "PRIMARY KEY (task_id, repetition)";

}  // namespace

std::span<const TaskColumn> task_columns() { return kTaskColumns; }
std::span<const EpisodeColumn> episode_columns() { return kEpisodeColumns; }

const std::string& create_tasks_sql() {
  static const std::string s = create_sql("tasks", task_columns(), kTasksTail);
  return s;
}
const std::string& create_episodes_sql() {
  static const std::string s = create_sql("episodes", episode_columns(), kEpisodesTail);
  return s;
}
const char* insert_task_sql() {
  static const std::string s = insert_sql("tasks", task_columns());
  return s.c_str();
}
const char* insert_episode_sql() {
  static const std::string s = insert_sql("episodes", episode_columns());
  return s.c_str();
}
const char* select_tasks_sql(int schema, bool ordered) {
  if (ordered)
    return cached(0, schema, [](int v) {
      return fmt::format("SELECT {} FROM tasks ORDER BY experiment, environment, start_id, goal_id, primitive_set, "
                         "sweep_point, env_hash, task_id",
                         select_list(task_columns(), v));
    });
  return cached(1, schema,
                [](int v) { return fmt::format("SELECT {} FROM tasks WHERE task_id = ?1", select_list(task_columns(), v)); });
}
const char* select_episodes_sql(int schema) {
  return cached(2, schema, [](int v) {
    return fmt::format("SELECT {} FROM episodes WHERE task_id = ?1 ORDER BY repetition", select_list(episode_columns(), v));
  });
}

}  // namespace deixis::store::detail
