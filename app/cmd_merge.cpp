// deixis merge OUT.db IN.db...: combine shard databases of one experiment.
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "deixis/store/merge.hpp"
#include "deixis/store/result_store.hpp"
#include "deixis/store/writer_lock.hpp"

namespace deixis::app {

namespace {
// The builds of deixis that wrote a database: its experiment row's and its
// runs'. Empty when it cannot be read (merge says why itself).
std::set<std::string> builds_of(const std::string& path) {
  std::set<std::string> out;
  try {
    const auto db = store::ResultStore::open_read_only(path);
    if (!db.meta().code_version.empty()) out.insert(db.meta().code_version);
    for (const auto& r : db.runs())
      if (!r.code_version.empty()) out.insert(r.code_version);
  } catch (const std::exception&) {
  }
  return out;
}
}  // namespace

void add_merge(CLI::App& app, int& exit_code) {
  struct Args {
    std::string out;
    std::vector<std::string> inputs;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "merge",
      "Combine shard databases of one experiment into OUT (new, or a database of the same experiment); a task in "
      "several inputs is kept once, and differing results for it are refused. Exit 0 ok, 1 error, 2 usage");
  cmd->add_option("out", a->out, "Output database (must not exist, or be a deixis database of the same experiment)")
      ->required();
  cmd->add_option("inputs", a->inputs, "Input databases")->required();
  cmd->callback([a, &exit_code] {
    const store::WriterLock lock(a->out);  // no run or merge writes OUT meanwhile
    if (!lock.removed_leftovers().empty())
      std::fprintf(stderr, "deixis merge: %s: removed %zu temporary file(s) a killed run or merge left beside it\n",
                   a->out.c_str(), lock.removed_leftovers().size());
    // Results of different builds in one set are only comparable if the
    // builds compute alike: merged, but said (as `run` says on resuming).
    std::set<std::string> builds;
    for (const auto& in : a->inputs) builds.merge(builds_of(in));
    builds.merge(builds_of(a->out));
    const auto s = store::merge_databases(a->out, a->inputs);
    if (builds.size() > 1) {
      std::string list;
      for (const auto& b : builds) list += (list.empty() ? "" : ", ") + b;
      std::fprintf(stderr,
                   "deixis merge: warning: %s now holds results written by %zu builds of deixis (%s): if they compute "
                   "differently, the result set mixes their results\n",
                   a->out.c_str(), builds.size(), list.c_str());
    }
    std::printf("%s\n", fmt::format("{}: merged {} input(s): {} task(s) added ({} episodes), {} already present with "
                                    "equal results{}",
                                    a->out, s.inputs, s.tasks_added, s.episodes_added, s.tasks_duplicate,
                                    s.created ? "" : " (into the existing database)")
                            .c_str());
    exit_code = 0;
  });
}

}  // namespace deixis::app
