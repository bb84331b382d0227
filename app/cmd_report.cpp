// deixis report DB --out DIR: the tables, meta.json and the HTML page (index.html) of a result set.
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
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
#include "deixis/report/csv_report.hpp"
#include "deixis/report/html_report.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::app {

namespace {

namespace fs = std::filesystem;

// Staging and set-aside folders of earlier reports of DIR whose process is
// gone (killed mid-write): the next report removes them.
void remove_stale(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string f = e.path().filename().string();
    for (const char* kind : {".staging.", ".old."}) {
      const std::string prefix = "." + name + kind;
      if (f.rfind(prefix, 0) != 0) continue;
      const std::string pid = f.substr(prefix.size());
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      const long p = std::stol(pid);
      if (p == ::getpid() || (::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH)) {
        std::error_code e2;
        fs::remove_all(e.path(), e2);
      }
    }
  }
}

// Each file under a temporary name first, renamed into place when all were
// written: each file is whole, the set is not (DIR holds folders of its own).
std::vector<std::string> write_each(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::vector<std::pair<fs::path, fs::path>> staged;  // (temporary, final)
  auto discard = [&staged] {
    std::error_code e;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, e);
  };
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
  std::vector<std::string> written;
  for (std::size_t i = 0; i < staged.size(); ++i) {
    const auto& [tmp, target] = staged[i];
    fs::rename(tmp, target, ec);
    if (ec) {
      staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", target.string(), ec.message()));
    }
    written.push_back(target.string());
  }
  return written;
}

// Writes the report as a set: every file goes into a staging folder beside
// DIR first, with hard links to whatever else DIR holds, and the staging
// folder then takes DIR's place in one atomic exchange (renameat2
// RENAME_EXCHANGE), so a reader or a crash sees the old report or the new
// one, never a mix. Where the exchange is not supported, DIR moves aside and
// the staging folder into its place: still never a mix, only a moment with
// no DIR. A DIR holding folders of its own is written file by file instead
// (each file atomic, the set not). A failure leaves DIR as it was.
std::vector<std::string> write_all(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [name, content] : files)
    if (!is_plain_file_name(name)) throw std::logic_error(fmt::format("report file name '{}' leaves the folder", name));
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error(fmt::format("{}: exists and is not a folder", dir));
  for (const auto& [name, content] : files)
    if (fs::is_directory(fs::path(dir) / name, ec))
      throw std::runtime_error(fmt::format("{}: is a folder; nothing written", (fs::path(dir) / name).string()));
  const fs::path target = fs::absolute(dir, ec).lexically_normal();
  const fs::path parent = target.parent_path();
  std::vector<fs::path> created;  // folders this call makes, deepest first: removed again on failure
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created.push_back(p);
    if (p == p.parent_path()) break;
  }
  auto remove_created = [&created] {
    std::error_code e;
    for (const auto& d : created) fs::remove(d, e);  // only if empty
  };
  if (!created.empty()) {
    fs::create_directories(parent, ec);
    if (ec) {
      remove_created();
      throw std::runtime_error(fmt::format("{}: cannot create the folder: {}; nothing written", parent.string(), ec.message()));
    }
  }
  bool has_subfolders = false;
  if (fs::is_directory(target, ec))
    for (const auto& e : fs::directory_iterator(target, ec)) has_subfolders = has_subfolders || e.is_directory();
  if (has_subfolders) return write_each(dir, files);

  remove_stale(parent, target.filename().string());
  const fs::path staging = parent / fmt::format(".{}.staging.{}", target.filename().string(), ::getpid());
  fs::remove_all(staging, ec);  // a leftover of an earlier process with this pid
  fs::create_directory(staging, ec);
  if (ec) {
    remove_created();
    throw std::runtime_error(fmt::format("{}: cannot create a folder beside it: {}; nothing written", dir, ec.message()));
  }
  auto discard = [&] {
    std::error_code e;
    fs::remove_all(staging, e);
    remove_created();
  };
  try {
    for (const auto& [name, content] : files) write_new_file((staging / name).string(), content, (target / name).string());
    if (fs::is_directory(target, ec))
      for (const auto& e : fs::directory_iterator(target, ec)) {
        const fs::path mine = staging / e.path().filename();
        if (fs::exists(mine)) continue;  // replaced by the new report
        fs::create_hard_link(e.path(), mine, ec);
        if (ec) fs::copy_file(e.path(), mine, ec);
        if (ec) throw std::runtime_error(fmt::format("{}: cannot keep it beside the new report: {}", e.path().string(), ec.message()));
      }
  } catch (const std::runtime_error& e) {
    discard();
    throw std::runtime_error(fmt::format("{}; nothing written", e.what()));
  }
  if (!fs::exists(target, ec)) {
    fs::rename(staging, target, ec);
  } else if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging, ec);  // the old report, now at the staging path
    ec.clear();
  } else {
    const fs::path old = parent / fmt::format(".{}.old.{}", target.filename().string(), ::getpid());
    fs::remove_all(old, ec);
    fs::rename(target, old, ec);
    if (!ec) fs::rename(staging, target, ec);
    if (!ec) fs::remove_all(old, ec);
  }
  if (ec) {
    discard();
    throw std::runtime_error(fmt::format("{}: cannot move the new report into place: {}", dir, ec.message()));
  }
  std::vector<std::string> written;
  for (const auto& [name, content] : files) written.push_back((fs::path(dir) / name).string());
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
