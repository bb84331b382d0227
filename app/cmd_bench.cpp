// deixis bench [--json]: the engine's hot paths, measured side by side.
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "deixis/perf/bench.hpp"

namespace deixis::app {

void add_bench(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<perf::BenchOptions>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("bench", "Measure ns per control step, sonar scan and sight line; parallel efficiency");
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->add_option("--repetitions", opt->repetitions, "Timed runs per figure (the median is reported)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--min-seconds", opt->min_seconds, "Least duration of one timed run")->capture_default_str();
  cmd->add_option("--catalog", opt->catalog_dir, "Catalog folder")->capture_default_str();
  cmd->add_flag("!--no-parallel", opt->parallel, "Skip the parallel-efficiency sweep");
  cmd->add_flag("!--no-planning", opt->planning, "Skip the planning-against-execution sweep");
  cmd->callback([opt, json, &exit_code] {
    if (!*json) opt->log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    const auto r = perf::run_bench(*opt);
    if (*json) {
      nlohmann::json j;
      for (const auto& [k, v] : r.values) j[k] = v;
      j["notes"] = r.notes;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      // Ratios (efficiency, growth) want decimals that ns and steps/s do not.
      for (const auto& [k, v] : r.values) std::printf(v < 100 ? "%-28s %14.3f\n" : "%-28s %14.1f\n", k.c_str(), v);
      for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
    }
    exit_code = 0;
  });
}

}  // namespace deixis::app
