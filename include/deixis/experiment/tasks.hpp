#pragma once
// Task expansion: environment x sweep point x start x goal x primitive set, in
// a deterministic order, with stable ids and seeds (docs/experiments.md).
//
// A task id depends only on what the task is (experiment seed, environment
// name and file hash, start, goal, primitive set, sweep point), never on its
// position in the expansion, the listing order, the thread or the shard that
// runs it: reordering environments, sets or sweep values in the file keeps
// every id and therefore every result.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "deixis/experiment/spec.hpp"

namespace deixis::experiment {

struct SweepPoint {
  std::vector<std::pair<std::string, double>> values;  // one per axis, in axis order
  std::string json;  // canonical JSON object (keys sorted), "{}" without a sweep
};

// The variants (in file order) times the cartesian product of the axes, the
// variants varying slowest, then the first axis; one empty point without either.
std::vector<SweepPoint> sweep_points(const Spec& spec);

// The spec's robot and catalog with a sweep point applied on top.
void apply_point(const SweepPoint& p, robot::RobotProfile& r, primitives::Catalog& c);

struct Task {
  std::string id;            // 16 lowercase hex digits of `hash`
  std::uint64_t hash = 0;    // stable task hash (shard assignment: hash % N)
  std::size_t env = 0;       // index into Spec::environments
  std::size_t point = 0;     // index into sweep_points(spec)
  std::string start, goal;   // ids
  std::string primitive_set; // set name
  // The pair's identity without the set: evaluation noise is seeded from it,
  // so two sets that choose the same plan get identical runs (paired comparisons).
  std::uint64_t pair_hash = 0;
  std::string pair_id;       // 16 lowercase hex digits of pair_hash
};

// Order: environments as listed, then sweep points, starts and goals in file
// order, primitive sets as listed. Ids are unique (duplicates are rejected by
// the loader); throws std::logic_error if two tasks would share an id.
std::vector<Task> expand(const Spec& spec, const std::vector<SweepPoint>& points);

std::uint64_t task_hash(std::uint64_t seed, const std::string& environment, const std::string& env_hash,
                        const std::string& start, const std::string& goal, const std::string& primitive_set,
                        const std::string& sweep_point_json);
// Identity of a start-goal pair at a sweep point, independent of the primitive set.
std::uint64_t pair_hash(std::uint64_t seed, const std::string& environment, const std::string& env_hash,
                        const std::string& start, const std::string& goal, const std::string& sweep_point_json);
// Noise seed of one repetition: StableHasher(id, repetition), where the runner
// passes the pair id (Task::pair_id), not the task id.
std::uint64_t repetition_seed(const std::string& task_id, int repetition);

// Whether k/n names a shard: 0 <= k < n.
inline bool is_shard(int k, int n) { return n >= 1 && k >= 0 && k < n; }
// Tasks of shard k of n: hash % n == k.
bool in_shard(const Task& t, int k, int n);

// Everything that decides the results, as canonical JSON (sorted keys, no
// file paths, no description): a database made by a different definition is
// refused. config_hash is the hex hash of that text.
std::string config_json(const Spec& spec);
std::string config_hash(const std::string& config_json);

}  // namespace deixis::experiment
