#pragma once
// deixis bench: measurements of the engine's hot paths, side by side in one
// process, on generated fields of constant wall density and on the catalog.
// Medians of several repetitions; results are nanoseconds of wall time.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "deixis/world/environment.hpp"

namespace deixis::perf {

struct BenchOptions {
  int repetitions = 5;             // medians over this many timed runs
  double min_seconds = 0.2;        // each timed run lasts at least this long
  std::string catalog_dir = "catalog";
  std::string environments_glob_dir = "environments";
  bool parallel = true;            // measure the runner's parallel efficiency
  std::string parallel_experiment = "experiments/bench.yaml";  // the fixed sweep it runs at 1 and 2 threads
  bool planning = true;            // measure planning against execution on a fixed catalog sweep
  std::string planning_experiment = "experiments/bench-plan.yaml";  // run on one thread
  std::function<void(const std::string&)> log;  // progress lines (may be empty)
};

struct BenchResult {
  std::map<std::string, double> values;  // step_ns_100, step_ns_10000, ...
  std::vector<std::string> notes;        // e.g. "the machine was loaded (load average 1.8)"
};

// A square field with `walls` wall segments (boxes of 4 segments) at a fixed
// density, landmarks on box faces, and starts/goals in its free space.
world::Environment generated_field(int walls, unsigned seed = 1);

BenchResult run_bench(const BenchOptions& opt);

}  // namespace deixis::perf
