#pragma once
// Each subcommand registers itself on the CLI11 app; its callback stores the
// process exit code (0 ok, 1 failure or invalid input, 2 usage error).
#include <CLI/CLI.hpp>

namespace deixis::app {

void add_validate(CLI::App& app, int& exit_code);
void add_draw(CLI::App& app, int& exit_code);
void add_episode(CLI::App& app, int& exit_code);
void add_plan(CLI::App& app, int& exit_code);
void add_bench(CLI::App& app, int& exit_code);
void add_run(CLI::App& app, int& exit_code);
void add_merge(CLI::App& app, int& exit_code);
void add_report(CLI::App& app, int& exit_code);
void add_compare(CLI::App& app, int& exit_code);
void add_reproduce(CLI::App& app, int& exit_code);
void add_import(CLI::App& app, int& exit_code);
void add_landmarks(CLI::App& app, int& exit_code);
void add_trace(CLI::App& app, int& exit_code);
void add_export(CLI::App& app, int& exit_code);
void add_info(CLI::App& app, int& exit_code);
void add_generate(CLI::App& app, int& exit_code);
void add_advise(CLI::App& app, int& exit_code);

}  // namespace deixis::app
