// deixis trace DB TASK REP --csv: one stored trace, at the stored (full) precision.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/usage_error.hpp"
#include "deixis/common/csv.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::app {

namespace {

std::string trace_csv(const std::vector<store::TracePoint>& pts) {
  std::string out = "t,x,y,heading_deg,head_pan_deg,cam_left_deg,cam_right_deg,speed,command_index\n";
  for (const auto& p : pts)
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", num(p.t), num(p.x), num(p.y), num(p.heading_deg),
                       num(p.head_pan_deg), num(p.cam_left_deg), num(p.cam_right_deg), num(p.speed), p.command_index);
  return out;
}

// The task ids that start with `id`, or the traced ones when none does.
std::string known_ids(const store::ResultStore& db, const std::string& id) {
  std::string list;
  int n = 0;
  for (const auto& [task, rep] : db.trace_index())
    if (task.rfind(id, 0) == 0 && n++ < 5) list += fmt::format("{}{} {}", list.empty() ? "" : ", ", task, rep);
  return list;
}

}  // namespace

void add_trace(CLI::App& app, int& exit_code) {
  struct Args {
    std::string db, task, out;
    int repetition = 0;
    bool csv = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("trace", "Export a stored trace (deixis trace DB TASK REP --csv; TASK: task_id of tasks.csv)");
  cmd->add_option("db", a->db, "Results database")->required();
  cmd->add_option("task", a->task, "Task id (tasks.csv task_id; a unique prefix will do)")->required();
  cmd->add_option("repetition", a->repetition, "Repetition (episodes.csv repetition)")->required()->check(CLI::NonNegativeNumber);
  cmd->add_flag("--csv", a->csv, "Write the samples as CSV (t s, x y m, angles deg, speed m/s, command_index)");
  cmd->add_option("--out,-o", a->out, "Write to this file instead of standard output");
  cmd->callback([a, &exit_code] {
    const auto db = store::ResultStore::open_read_only(a->db);
    std::string task = a->task;
    if (!db.task(task, {.episodes = false, .traces = false})) {
      // A unique prefix of a stored task id.
      std::string match;
      int n = 0;
      for (const auto& t : db.tasks())
        if (t.task_id.rfind(task, 0) == 0) match = t.task_id, ++n;
      if (n != 1)
        throw UsageError(n == 0 ? fmt::format("{}: no task '{}' (task_id as in tasks.csv)", a->db, task)
                                : fmt::format("{}: '{}' is the start of {} task ids; give more of it", a->db, task, n));
      task = match;
    }
    const auto pts = db.trace(task, a->repetition);
    if (!pts) {
      const auto traced = known_ids(db, task);
      throw UsageError(fmt::format("{}: task {} repetition {} has no stored trace{}", a->db, task, a->repetition,
                                   traced.empty() ? " (traces: in the experiment chooses which are kept)"
                                                  : fmt::format(" (traced: {})", traced)));
    }
    if (!a->csv) {
      const double t = pts->empty() ? 0 : pts->back().t;
      std::printf("task %s repetition %d: %zu samples over %.1f s (--csv for the samples)\n", task.c_str(), a->repetition,
                  pts->size(), t);
    } else if (a->out.empty()) {
      std::fputs(trace_csv(*pts).c_str(), stdout);
    } else {
      write_file_atomic(a->out, trace_csv(*pts));
      std::printf("%s\n", a->out.c_str());
    }
    exit_code = 0;
  });
}

}  // namespace deixis::app
