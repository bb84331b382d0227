// deixis report DB --out DIR: the tables, meta.json and the HTML page (index.html) of a result set.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "report/csv_report.hpp"
#include "report/html_report.hpp"
#include "store/result_store.hpp"

namespace deixis::app {

namespace {

namespace fs = std::filesystem;

// Writes every file under a temporary name first and renames them into place
// only when all were written, so a failure leaves the folder as it was.
std::vector<std::string> write_all(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [name, content] : files)
    if (!is_plain_file_name(name)) throw std::logic_error(fmt::format("report file name '{}' leaves the folder", name));
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error(fmt::format("{}: exists and is not a folder", dir));
  std::vector<fs::path> created;  // folders this call makes, deepest first: removed again on failure
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the folder: {}", dir, ec.message()));
  std::vector<std::pair<fs::path, fs::path>> staged;  // (temporary, final)
  auto discard = [&staged, &created] {
    std::error_code e;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, e);
    for (const auto& d : created) fs::remove(d, e);  // only if empty
  };
  for (const auto& [name, content] : files)
    if (fs::is_directory(fs::path(dir) / name, ec)) {
      discard();
      throw std::runtime_error(fmt::format("{}: is a folder; nothing written", (fs::path(dir) / name).string()));
    }
  for (const auto& [name, content] : files) {
    const fs::path target = fs::path(dir) / name;
    const fs::path tmp = fs::path(dir) / fmt::format(".{}.tmp.{}", name, ::getpid());
    fs::remove(tmp, ec);  // a leftover of an earlier process with this pid
    try {
      write_new_file(tmp.string(), content, target.string());
    } catch (const std::runtime_error& e) {
      discard();
      throw std::runtime_error(fmt::format("{}; nothing written", e.what()));
    }
    staged.emplace_back(tmp, target);
  }
  // Renames cannot run out of space; one failing (a folder appeared meanwhile)
  // leaves the files renamed before it in place.
  std::vector<std::string> written;
  for (std::size_t i = 0; i < staged.size(); ++i) {
    const auto& [tmp, target] = staged[i];
    fs::rename(tmp, target, ec);
    if (ec) {
      staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(i));
      created.clear();
      discard();
      throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", target.string(), ec.message()));
    }
    written.push_back(target.string());
  }
  return written;
}

}  // namespace

void add_report(CLI::App& app, int& exit_code) {
  struct Args {
    std::string db, out;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("report", "Write the report of a results database into a folder: episodes.csv, "
                                           "tasks.csv, coverage.csv, meta.json and index.html (docs/reports.md)");
  cmd->add_option("db", a->db, "Results database")->required();
  cmd->add_option("--out", a->out, "Output folder (created if missing)")->required();
  cmd->callback([a, &exit_code] {
    // verify: a damaged file is refused before anything is computed from it.
    const auto db = store::ResultStore::open_read_only(a->db, /*verify=*/true);
    // Everything is computed before anything is written.
    auto files = report::csv_files(db);
    files.emplace_back("meta.json", report::meta_json(db).dump(2) + "\n");
    files.emplace_back("index.html", report::html_report(db));
    for (const auto& path : write_all(a->out, files)) std::printf("%s\n", path.c_str());
    exit_code = 0;
  });
}

}  // namespace deixis::app
