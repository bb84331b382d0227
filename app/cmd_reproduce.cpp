// deixis reproduce: runs the paper's simulated experiments (Crisman 1993,
// sections 4.4-4.6) and writes docs/paper-reproduction.md, its HTML page and
// figures. Exit 0 when every claim is reproduced, 1 otherwise.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "deixis/paper/reproduce.hpp"

namespace deixis::app {

namespace {
void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", p.string()));
}
}  // namespace

void add_reproduce(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("reproduce", "Reproduce the paper's simulated results: docs/paper-reproduction.md");
  auto source = std::make_shared<std::string>(".");
  auto out = std::make_shared<std::string>("docs");
  auto robot = std::make_shared<std::string>("catalog/robots/crisman1993.yaml");
  cmd->add_option("--source", *source, "Checkout holding environments/ and catalog/")->capture_default_str();
  cmd->add_option("--out", *out, "Folder for paper-reproduction.md, .html and figures/")->capture_default_str();
  cmd->add_option("--robot", *robot, "Robot profile, relative to --source")->capture_default_str();
  cmd->callback([source, out, robot, &exit_code] {
    auto o = paper::default_options(*source);
    o.robot = *robot;
    const auto rep = paper::reproduce(o);
    const std::filesystem::path dir(*out);
    std::filesystem::create_directories(dir / "figures");
    write_file(dir / "paper-reproduction.md", paper::markdown(rep));
    write_file(dir / "paper-reproduction.html", paper::html(rep));
    for (const auto& f : rep.figures) write_file(dir / "figures" / (f.id + ".svg"), f.svg);
    int held = 0;
    for (const auto& c : rep.claims) {
      held += c.holds;
      std::printf("%-24s %s  %s\n", c.id.c_str(), c.holds ? "reproduced    " : "NOT reproduced", c.measured.c_str());
    }
    std::printf("%d of %zu claims reproduced; wrote %s\n", held, rep.claims.size(), (dir / "paper-reproduction.md").c_str());
    exit_code = rep.all_hold() ? 0 : 1;
  });
}

}  // namespace deixis::app
