#pragma once
// A resolved experiment (experiments/NAME.yaml, format: docs/experiments.md)
// as plain data: the environments loaded and validated for its robot, the
// robot profile and primitive catalog with the fixed overrides applied, and
// the sweep grid. Built by load::load_experiment; read by expansion and the runner.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "deixis/plan/planner.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::experiment {

// One swept parameter: a dotted path (robot.X or primitives.P.K) and its values,
// in the unit the path names (degrees for _deg).
struct SweepAxis {
  std::string path;
  std::vector<double> values;  // non-empty, distinct, each valid for the path
};

struct EpisodeBudget {
  double max_time_s = 900.0;          // s of simulated time per noisy execution
  std::uint64_t max_steps = 200000;   // control periods per noisy execution
};

// Which repetitions of a task keep a trace (`traces:` in the experiment file).
// Chosen by repetition order, never by scheduling, and never changing a result.
enum class TraceMode {
  first,     // the first `Spec::traces` repetitions (0: none)
  failures,  // the first failing repetition of each outcome, and the first success
  all,       // every repetition
};

// An environment an experiment names by family (`{family: office, seeds: [0, 99]}`)
// rather than by file: what made it, for the record (config, store, resume).
struct GeneratedEnvironment {
  std::string name;        // the environment's name
  std::string family;      // generate::Family::name
  std::uint64_t seed = 0;
  int version = 0;         // the family's generator version
  std::vector<std::pair<std::string, double>> params;  // every parameter (defaults included), sorted by name
  std::string format;      // "": as generated; movingai | ros: written in that grid format and imported back
  double cell_m = 0;       // m per cell of that format (0 without one)
  std::string yaml;        // the environment file `deixis generate` would write; its hash is the file_hash
};

struct Spec {
  std::string name;         // experiment name (safe as a file name)
  std::string description;
  std::string source_file;  // the experiment file as given ("" when built in code)
  std::string file_hash;    // hex hash of its bytes

  // Environments in listed order (glob matches sorted by path), each at most once.
  std::vector<world::Environment> environments;  // file_hash set; source_file set for files ("" when generated)
  std::vector<GeneratedEnvironment> generated;   // the generated ones among them, in listed order
  std::vector<std::string> primitive_sets;       // names, listed order
  std::string robot;                             // name or path as written
  std::string robot_file, robot_file_hash;       // resolved path, hex hash of its bytes
  std::string catalog_file_hash;                 // hex hash of <catalog_dir>/primitives.yaml
  robot::RobotProfile robot_profile;             // with `params` applied
  primitives::Catalog catalog;                   // with `params` applied
  std::string catalog_dir = "catalog";

  int repetitions = 10;       // noisy executions per task, >= 1
  std::uint64_t seed = 1;     // base seed of every task id and repetition seed
  plan::Bounds planner;
  int traces = 1;             // TraceMode::first: repetitions per task (0..repetitions) that keep a trace
  TraceMode trace_mode = TraceMode::first;
  EpisodeBudget episode;

  // Fixed overrides (file `params`, then --param), already applied above; kept for the record.
  std::vector<std::pair<std::string, double>> params;
  // Sweep axes in the file's order; the grid is their cartesian product.
  std::vector<SweepAxis> sweep;
  // Optional explicit points (`variants`), each setting the same paths; the
  // grid is variants x the sweep axes. Empty: the axes alone.
  std::vector<std::vector<std::pair<std::string, double>>> variants;

  // Optional restriction of pairs: only these start / goal ids (empty: all).
  std::vector<std::string> starts, goals;

  // The generated record of an environment, or nullptr for one read from a file.
  const GeneratedEnvironment* generated_for(const std::string& env_name) const {
    for (const auto& g : generated)
      if (g.name == env_name) return &g;
    return nullptr;
  }
};

}  // namespace deixis::experiment
