#pragma once
// OMPL benchmark logs of a result set, for Planner Arena (plannerarena.org)
// and OMPL's own ompl_benchmark_statistics: one experiment per environment,
// start-goal pair and sweep point; one planner per primitive set; one run per
// execution. Format: OMPL's "benchmark logfile format" (docs/reports.md).
#include <string>
#include <utility>
#include <vector>

#include "deixis/store/result_store.hpp"

namespace deixis::exports {

// (file name, content) per experiment, in task-identity order; names are
// plain file names (no folder), unique within the result set.
std::vector<std::pair<std::string, std::string>> ompl_logs(const store::ResultStore& s);

// The per-run properties, in the order each run's values are written
// ("name TYPE" as OMPL declares them; the script turns spaces into '_').
const std::vector<std::string>& ompl_run_properties();

}  // namespace deixis::exports
