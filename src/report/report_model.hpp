#pragma once
// The HTML report's model: what its pages show, read from the store once into
// plain structs (collection apart from analysis, as OMPL's benchmark tools do).
// The sections (report_sections.hpp) and the chart data (report_charts.hpp)
// read only this; none of them parses the configuration JSON.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/report/csv_report.hpp"
#include "deixis/report/html_report.hpp"
#include "deixis/sim/command.hpp"
#include "deixis/store/records.hpp"
#include "deixis/store/result_store.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One execution of a plan (or the stand-in row of a pair without one).
struct RunData {
  int rep = 0;
  std::uint64_t seed = 0;
  bool success = false;
  bool executed = false;       // the plan ran (a pair without a plan has rows that never executed)
  std::string outcome, detail;
  double path_m = kNaN, ref_m = kNaN;  // m; NaN when undefined (not executed, unreachable)
  double spl = kNaN;                   // S * l / max(p, l)
  double soft_spl = kNaN;              // (1 - d_T / d_0) * l / max(p, l), clipped to [0, 1]
  double goal_distance_m = kNaN;       // d_T: geodesic distance from the end to the goal (run_measures.hpp)
  double time_s = kNaN, clearance_m = kNaN;
  int commands_issued = 0, commands_completed = 0;
  double final_x = kNaN, final_y = kNaN;
  int trace = -1;  // index into ReportModel::traces, -1 without an embedded trace
};

// A stored trace, thinned for display (the full one: `deixis trace`).
struct TraceData {
  int task = 0;  // index into ReportModel::tasks
  int repetition = 0;
  std::size_t stored_points = 0;          // samples in the store
  std::vector<store::TracePoint> points;  // thinned for the map
  struct Series {
    std::vector<double> t, cam_left, cam_right, head_pan, heading, speed;
    std::vector<int> command;
  } series;  // thinned time series for the charts
};

struct TaskData {
  PairSummary p;
  std::vector<sim::Command> commands;
  int sweep = 0;               // index into ReportModel::points
  std::string failure_detail;  // the first failed episode's reason
  double spl_sum = 0, spl_sq = 0;
  double time_sum = 0;
  std::vector<int> traces;     // indices into ReportModel::traces
  std::vector<RunData> runs;   // per repetition
};

struct EnvData {
  std::string name, hash;
  std::optional<world::Environment> env;
  std::string problem;  // why the map is missing
};

struct SweepPoint {
  std::string text;       // canonical JSON
  nlohmann::json values;  // the swept values (an object)
  std::string label;
};

// What the report uses of the experiment's configuration, read once.
struct ExperimentInfo {
  std::string description;
  std::optional<int> repetitions;
  std::string robot;                  // profile name
  double robot_radius_m = 0;
  std::vector<std::pair<std::string, std::string>> params;  // the experiment's overrides, KEY=VALUE text
  std::vector<nlohmann::json> variants;                     // variants: the listed parameter sets, in order
  std::map<std::string, std::vector<std::string>> set_primitives;  // primitive set -> its primitives
};
ExperimentInfo experiment_info(const std::string& config_json);

// (environment, sweep point, start, goal[, set])
using PairKey = std::tuple<std::string, int, std::string, std::string>;
using TaskKey5 = std::tuple<std::string, int, std::string, std::string, std::string>;

struct ReportModel {
  HtmlReportOptions opt;
  std::string db_path;
  store::ExperimentMeta meta;
  store::StoreSummary summary;
  std::vector<store::RunInfo> store_runs;
  ExperimentInfo info;
  std::vector<TaskData> tasks;  // task-identity order
  std::vector<TraceData> traces;
  std::size_t traces_skipped = 0;
  std::vector<CoverageRow> coverage;
  std::vector<std::string> sets;  // ordered: fewest primitives first
  std::map<std::string, std::string> set_colours;
  std::vector<SweepPoint> points;  // sorted by value (variants: in the experiment's order)
  std::vector<std::string> sweep_keys;
  std::map<std::string, std::string> short_key;  // dotted key -> shortest unique suffix
  bool variants = false;
  std::vector<std::string> env_order;  // as the tasks come
  std::map<std::string, EnvData> envs;
  std::map<std::string, std::string> env_files;  // environment -> its page's file name

  bool swept() const { return points.size() > 1 || (points.size() == 1 && points[0].text != "{}"); }
  int set_rank(const std::string& s) const;
  std::string set_colour(const std::string& s) const;
  int env_index(const std::string& env) const;
  const world::Landmark* landmark(const std::string& env, const std::string& id) const;
  std::string landmark_label(const std::string& env, const std::string& id) const;
  // Starts and goals of an environment that occur in tasks, in file order.
  std::pair<std::vector<std::string>, std::vector<std::string>> ends(const std::string& env) const;
  std::map<TaskKey5, int> task_index() const;
  // Per pair: the tasks of every set, smallest set first.
  std::map<PairKey, std::vector<int>> pairs_by_ends() const;
  const RunData* run(const TraceData& tr) const;  // the execution a trace belongs to
};

// One environment's page: its tasks and traces, numbered from 0 on the page.
struct PageIndex {
  std::string env;
  std::vector<int> tasks, traces;  // model indices, in model order
  std::map<int, int> task_local, trace_local;
};
PageIndex page_index(const ReportModel& m, const std::string& env);

// A pair covered by a primitive set and not by a larger set containing it
// (the design says a larger set never does worse: each is a finding).
struct WorsePair {
  int small = 0, large = 0;  // task indices
};
std::vector<WorsePair> worse_pairs(const ReportModel& m);
bool contains_set(const ReportModel& m, const std::string& large, const std::string& small);

// The one pass over the store (one read transaction).
ReportModel gather_model(const store::ResultStore& db, const HtmlReportOptions& opt);

// Small helpers the pages share.
double round_to(double v, double step);
nlohmann::json num_or_null(double v);
std::string value_text(const nlohmann::json& v);
std::string rate_colour(double r);  // cell colour of a success rate 0..1
std::string pct(double v);
std::string pct_interval(const Interval& i);

}  // namespace deixis::report
