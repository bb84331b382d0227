// deixis merge OUT.db IN.db...: combine shard databases of one experiment.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "deixis/store/merge.hpp"
#include "deixis/store/writer_lock.hpp"

namespace deixis::app {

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
    const auto s = store::merge_databases(a->out, a->inputs);
    std::printf("%s\n", fmt::format("{}: merged {} input(s): {} task(s) added ({} episodes), {} already present with "
                                    "equal results{}",
                                    a->out, s.inputs, s.tasks_added, s.episodes_added, s.tasks_duplicate,
                                    s.created ? "" : " (into the existing database)")
                            .c_str());
    exit_code = 0;
  });
}

}  // namespace deixis::app
