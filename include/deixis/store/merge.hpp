#pragma once
// Merging shard databases of one experiment, and the equality of two task
// results that merge (and the determinism tests) rely on.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "deixis/store/records.hpp"
#include "deixis/store/result_store.hpp"

namespace deixis::store {

// Two inputs hold the same task with different results.
class MergeConflict : public StoreError {
 public:
  using StoreError::StoreError;
};

// Why two records of the same task are not the same result, or nullopt when
// they are. Compares the identity, status and error, the plan's outcome
// (status, detail, commands, words, lengths, budget, best distance, command
// bound, validation runs/successes, lower bound, accepted) and every episode
// row bit for bit; ignores wall-clock and scheduling-dependent fields and
// planning costs (wall_s, plan_wall_s, attempts, planner cache statistics,
// sim_steps, expansions, candidates, rollouts, rollout_steps) and traces.
std::optional<std::string> result_difference(const TaskRecord& a, const TaskRecord& b);

struct MergeStats {
  std::size_t inputs = 0;
  std::size_t tasks_added = 0;      // new in OUT
  std::size_t tasks_duplicate = 0;  // already present (in OUT or an earlier input) with equal results
  std::size_t episodes_added = 0;
  std::size_t environments_added = 0;
  bool created = false;             // OUT did not exist before
};

// Merges `inputs` into `out`, all or nothing. `out` must not exist (it is then
// built under a temporary name and linked into place) or be a deixis database
// of the same experiment (merged in one transaction). Throws ExperimentMismatch
// when the inputs (or out) disagree on the experiment, MergeConflict naming the
// task when a duplicate disagrees, NotADeixisDatabase for a foreign file, and
// std::invalid_argument when out is also an input. On error nothing is changed.
MergeStats merge_databases(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace deixis::store
