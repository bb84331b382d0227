// deixis: batch experiment harness for deictic navigation primitives.
#include <cstdio>
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/usage_error.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/names.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/common/version.hpp"

namespace {

// CLI11 checks required options before it looks at unknown ones, so a
// mistyped `--strat` would read "--start is required": name it first.
std::string unknown_option(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  CLI::App* sub = nullptr;
  try {
    sub = app.get_subcommand(argv[1]);
  } catch (const CLI::OptionNotFound&) {
    return "";
  }
  std::vector<std::string> known{"--help", "--help-all"};
  for (const auto* o : sub->get_options())
    for (const auto& n : o->get_lnames())
      if (std::find(known.begin(), known.end(), "--" + n) == known.end()) known.push_back("--" + n);
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), name) == known.end())
      return fmt::format("deixis {}: unknown option {}{}", argv[1], name, deixis::name_hint(name, known));
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"deixis: catalog deictic navigation primitives across environments"};
  app.require_subcommand(1);
  app.set_version_flag("--version", deixis::version() + " (" + deixis::code_version() + ")");
  int exit_code = 0;
  deixis::app::add_validate(app, exit_code);
  deixis::app::add_draw(app, exit_code);
  deixis::app::add_episode(app, exit_code);
  deixis::app::add_plan(app, exit_code);
  deixis::app::add_bench(app, exit_code);
  deixis::app::add_run(app, exit_code);
  deixis::app::add_merge(app, exit_code);
  deixis::app::add_report(app, exit_code);
  deixis::app::add_compare(app, exit_code);
  deixis::app::add_reproduce(app, exit_code);
  deixis::app::add_import(app, exit_code);
  deixis::app::add_landmarks(app, exit_code);
  deixis::app::add_trace(app, exit_code);
  deixis::app::add_export(app, exit_code);
  deixis::app::add_info(app, exit_code);
  deixis::app::add_generate(app, exit_code);
  deixis::app::add_advise(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const auto u = unknown_option(app, argc, argv); !u.empty()) {
      std::fprintf(stderr, "%s\n", u.c_str());
      return 2;
    }
    app.exit(e);
    return 2;
  } catch (const deixis::app::UsageError& e) {
    std::fprintf(stderr, "deixis: %s\n", e.what());
    return 2;
  } catch (const deixis::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const deixis::Error& e) {
    switch (e.kind()) {
      case deixis::ErrorKind::bad_input:  // a value given on the command line, refused by the library
        std::fprintf(stderr, "deixis: %s\n", e.what());
        return 2;
      case deixis::ErrorKind::contract_violation:  // a bug, not the user's doing
        std::fprintf(stderr, "deixis: internal error (contract violation): %s\n", e.what());
        return 1;
      case deixis::ErrorKind::io:
        break;
    }
    std::fprintf(stderr, "deixis: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deixis: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
