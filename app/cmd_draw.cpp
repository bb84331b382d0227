// deixis draw ENV.yaml --out FILE.svg
#include <cstdio>
#include <fstream>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/render/svg_map.hpp"

namespace deixis::app {

void add_draw(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("draw", "Render an environment to SVG");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto width = std::make_shared<double>(900);
  cmd->add_option("env", *file, "Environment YAML file")->required();
  cmd->add_option("--out,-o", *out, "Output SVG file")->required();
  cmd->add_option("--width", *width, "Width in pixels")->check(CLI::Range(100.0, 20000.0));
  cmd->callback([file, out, width, &exit_code] {
    const auto env = load::load_environment(*file);
    render::SvgMapOptions opt;
    opt.width_px = *width;
    write_file_atomic(*out, render::svg_map(env, opt));
    std::printf("%s\n", out->c_str());
    exit_code = 0;
  });
}

}  // namespace deixis::app
