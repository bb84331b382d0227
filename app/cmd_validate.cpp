// deixis validate FILE...: check environment (and other catalog) files.
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "load/environment_file.hpp"

namespace deixis::app {

void add_validate(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("validate", "Check environment files; print a summary table when all are valid");
  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("files", *files, "YAML files to check")->required();
  cmd->add_flag("-q,--quiet", *quiet, "Print problems only, no summary table");
  cmd->callback([files, quiet, &exit_code] {
    int bad = 0;
    std::vector<std::string> rows;
    for (const auto& f : *files) {
      auto c = load::check_environment_file(f);
      for (const auto& p : c.problems) std::fprintf(stderr, "%s\n", p.str().c_str());
      if (!c.env) {
        ++bad;
        continue;
      }
      const auto& e = *c.env;
      rows.push_back(fmt::format("{:<28} {:>6} {:>9} {:>9} {:>6} {:>5}", e.name, e.wall_count(), e.obstacles.size(),
                                 e.landmarks.size(), e.starts.size(), e.goals.size()));
    }
    if (!*quiet && !rows.empty()) {
      std::printf("%s\n", fmt::format("{:<28} {:>6} {:>9} {:>9} {:>6} {:>5}", "environment", "walls", "obstacles",
                                      "landmarks", "starts", "goals").c_str());
      for (const auto& r : rows) std::printf("%s\n", r.c_str());
    }
    std::fprintf(bad ? stderr : stdout, "%zu file(s) checked, %d invalid\n", files->size(), bad);
    exit_code = bad ? 1 : 0;
  });
}

}  // namespace deixis::app
