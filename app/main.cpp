// deixis: batch experiment harness for deictic navigation primitives.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/usage_error.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/common/version.hpp"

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
