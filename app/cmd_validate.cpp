// deixis validate FILE...: check environment (and other catalog) files.
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "deixis/load/any_file.hpp"
#include "deixis/load/environment_file.hpp"

namespace deixis::app {

void add_validate(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("validate", "Check environment, robot, primitive catalog and experiment files (kind from place or keys)");
  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  auto catalog_dir = std::make_shared<std::string>("catalog");
  cmd->add_option("files", *files, "YAML files to check")->required();
  cmd->add_flag("-q,--quiet", *quiet, "Print problems only, no summary table");
  cmd->add_option("--catalog", *catalog_dir, "Catalog folder experiments resolve against")->capture_default_str();
  cmd->callback([files, quiet, catalog_dir, &exit_code] {
    int bad = 0;
    std::vector<std::string> rows;
    std::vector<std::string> others;
    for (const auto& f : *files) {
      if (load::detect_kind(f) != load::FileKind::environment) {
        auto c = load::check_any_file(f, *catalog_dir);
        for (const auto& p : c.problems) std::fprintf(stderr, "%s\n", p.str().c_str());
        if (!c.ok) ++bad;
        else others.push_back(fmt::format("{} {} ({}): {}", load::to_string(c.kind), c.name, f, c.summary));
        continue;
      }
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
    if (!*quiet)
      for (const auto& o : others) std::printf("%s\n", o.c_str());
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
