// deixis generate FAMILY --seed S --count N --out DIR: environments of a family (docs/generate.md).
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/usage_error.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/common/error.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/generate/generate.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/load/ros_map_file.hpp"

namespace deixis::app {

namespace {

struct GenArgs {
  std::string family, out, format = "yaml";
  std::uint64_t seed = 0;
  int count = 1;
  double cell = 0.1;
  std::vector<std::string> params;
  bool list = false;
};

void print_families() {
  for (const auto& f : generate::families()) {
    std::printf("%s (version %d): %s\n", f.name.c_str(), f.version, f.what.c_str());
    for (const auto& p : f.params)
      std::printf("  %-20s %8g  [%g, %g] %s%s: %s\n", p.name.c_str(), p.def, p.min, p.max, p.unit.c_str(),
                  p.integer ? ", whole" : "", p.what.c_str());
  }
}

void write_one(const GenArgs& a, const generate::Generated& g) {
  namespace fs = std::filesystem;
  const std::string base = (fs::path(a.out) / g.env.name).string();
  if (a.format == "yaml") {
    const std::string text = load::environment_yaml(g.env, generate::header_lines(g));
    auto check = load::check_environment_text(text, base + ".yaml");
    if (!check.env) {  // a generator bug: say so, write nothing
      Diagnostics d = check.problems;
      d.insert(d.begin(), Diagnostic{base + ".yaml", 0, 0, "", "the generated environment is not valid (nothing written):"});
      throw InputError(std::move(d));
    }
    write_file_atomic(base + ".yaml", text);
    std::printf("%s.yaml: %zu obstacles, %zu landmarks, %zu starts, %zu goals\n", base.c_str(), g.env.obstacles.size(),
                g.env.landmarks.size(), g.env.starts.size(), g.env.goals.size());
    return;
  }
  const auto grid = generate::rasterize(g.env, a.cell);
  if (a.format == "movingai") {
    const std::string map = g.env.name + ".map";
    write_file_atomic(base + ".map", generate::movingai_map_text(grid));
    write_file_atomic(base + ".map.scen", generate::movingai_scen_text(g.env, grid, map));
    std::printf("%s.map (+ .scen): %d x %d cells of %g m; import with --cell-size %g --scen %s.map.scen\n", base.c_str(),
                grid.width, grid.height, a.cell, a.cell, base.c_str());
  } else {
    write_file_atomic(base + ".pgm", generate::pgm_bytes(grid));
    write_file_atomic(base + ".yaml", load::ros_map_yaml_text(g.env.name + ".pgm", a.cell, grid.origin));
    std::printf("%s.yaml (+ .pgm): %d x %d pixels of %g m\n", base.c_str(), grid.width, grid.height, a.cell);
  }
}

}  // namespace

void add_generate(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<GenArgs>();
  auto* cmd = app.add_subcommand("generate", "Generate environments of a family (office, home, maze, warehouse, rocks)");
  cmd->add_option("family", a->family, "Family: office, home, maze, warehouse or rocks (--list: their parameters)");
  cmd->add_option("--seed", a->seed, "First seed")->capture_default_str();
  cmd->add_option("--count", a->count, "Environments to write, seeds S..S+N-1")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--out,-o", a->out, "Folder to write into (created)");
  cmd->add_option("--param", a->params, "Family parameter KEY=VALUE (repeatable; units in --list)");
  cmd->add_option("--format", a->format, "yaml (an environment), movingai (.map and .scen) or ros (map_server .yaml and .pgm)")
      ->check(CLI::IsMember({"yaml", "movingai", "ros"}))
      ->capture_default_str();
  cmd->add_option("--cell-size", a->cell, "movingai, ros: cell or pixel size, m")->capture_default_str();
  cmd->add_flag("--list", a->list, "List the families and their parameters");
  cmd->callback([a, &exit_code] {
    if (a->list) {
      print_families();
      exit_code = 0;
      return;
    }
    if (a->family.empty()) throw UsageError("generate: name a family (or --list)");
    if (a->out.empty()) throw UsageError("generate: --out DIR is required");
    if (!generate::find_family(a->family)) throw UsageError(fmt::format("generate: no family named '{}' (--list shows them)", a->family));
    if (!(a->cell > 0)) throw UsageError("--cell-size must be > 0");
    std::vector<std::pair<std::string, double>> params;
    for (const auto& p : a->params) {
      try {
        params.push_back(experiment::parse_assignment(p));
      } catch (const std::exception& e) {
        throw UsageError(fmt::format("--param: {}", e.what()));
      }
    }
    try {
      generate::resolve_params(*generate::find_family(a->family), params);
    } catch (const Error& e) {
      throw UsageError(fmt::format("--param: {}", e.what()));
    }
    std::filesystem::create_directories(a->out);
    for (int i = 0; i < a->count; ++i) write_one(*a, generate::generate(a->family, a->seed + static_cast<std::uint64_t>(i), params));
    exit_code = 0;
  });
}

}  // namespace deixis::app
