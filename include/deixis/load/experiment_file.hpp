#pragma once
// experiments/NAME.yaml -> experiment::Spec (format: docs/experiments.md).
// Loads and checks everything the experiment names (environments, for its
// robot's radius; the robot; the primitive catalog; every parameter path and
// sweep value), so that a bad experiment fails before anything runs.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/experiment/spec.hpp"

namespace deixis::load {

struct ExperimentOptions {
  std::string catalog_dir = "catalog";            // primitives.yaml, robots/
  std::string environments_dir = "environments";  // where bare environment names live
  // Extra fixed overrides, applied after the file's `params`; their problems
  // are located at `params_origin` (the CLI: "--param").
  std::vector<std::pair<std::string, double>> params;
  std::string params_origin = "overrides";
};

struct ExperimentCheck {
  std::optional<experiment::Spec> spec;  // set when valid
  Diagnostics problems;                  // every problem, located (FILE:LINE:COL: $.path: message)
};

// Never throws for bad input.
ExperimentCheck check_experiment_file(const std::string& path, const ExperimentOptions& opt = {});
ExperimentCheck check_experiment_text(const std::string& text, const std::string& display_name,
                                      const ExperimentOptions& opt = {});
// Throws InputError with every problem.
experiment::Spec load_experiment(const std::string& path, const ExperimentOptions& opt = {});

}  // namespace deixis::load
