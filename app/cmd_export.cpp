// deixis export DB --format ompl|ndjson --out DIR: a result set in another tool's format.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "app/usage_error.hpp"
#include "deixis/export/ndjson.hpp"
#include "deixis/export/ompl.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::app {

void add_export(CLI::App& app, int& exit_code) {
  struct Args {
    std::string db, format, out;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "export", "Export a results database: OMPL benchmark logs for Planner Arena (--format ompl) or NDJSON");
  cmd->add_option("db", a->db, "Results database")->required();
  cmd->add_option("--format", a->format, "ompl: one benchmark log per environment and pair (ompl_benchmark_statistics); "
                                         "ndjson: episodes.ndjson and tasks.ndjson")
      ->required()
      ->check(CLI::IsMember({"ompl", "ndjson"}));
  cmd->add_option("--out,-o", a->out, "Output folder (created if missing)")->required();
  cmd->callback([a, &exit_code] {
    const auto db = store::ResultStore::open_read_only(a->db, /*verify=*/true);
    std::vector<std::pair<std::string, std::string>> files;  // everything computed before anything is written
    if (a->format == "ompl") {
      files = exports::ompl_logs(db);
    } else {
      std::ostringstream e, t;
      exports::write_episodes_ndjson(db, e);
      exports::write_tasks_ndjson(db, t);
      files = {{"episodes.ndjson", e.str()}, {"tasks.ndjson", t.str()}};
    }
    std::error_code ec;
    if (std::filesystem::exists(a->out, ec) && !std::filesystem::is_directory(a->out, ec))
      throw UsageError(fmt::format("--out: {} exists and is not a folder", a->out));
    std::filesystem::create_directories(a->out, ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot create the folder: {}", a->out, ec.message()));
    for (const auto& [name, content] : files) write_file_atomic((std::filesystem::path(a->out) / name).string(), content);
    std::printf("%s: %zu %s written\n", a->out.c_str(), files.size(), files.size() == 1 ? "file" : "files");
    exit_code = 0;
  });
}

}  // namespace deixis::app
