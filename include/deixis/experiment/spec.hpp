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

struct Spec {
  std::string name;         // experiment name (safe as a file name)
  std::string description;
  std::string source_file;  // the experiment file as given ("" when built in code)
  std::string file_hash;    // hex hash of its bytes

  // Environments in listed order (glob matches sorted by path), each at most once.
  std::vector<world::Environment> environments;  // source_file and file_hash set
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
  int traces = 1;             // repetitions per task (0..repetitions) that keep a trace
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
};

}  // namespace deixis::experiment
