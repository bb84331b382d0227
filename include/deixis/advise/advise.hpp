#pragma once
// The landmark advisor (docs/advise.md): from a finished sweep, the pairs of
// one environment that are not covered, and K new landmarks, chosen among the
// automatic candidates (mapimport::auto_landmarks), that together cover the
// most of them. Greedy with lazy re-evaluation (CELF): a candidate's gain is
// the number of still-uncovered pairs whose re-planned search, with the
// landmarks chosen so far and the candidate added, finds an accepted plan;
// a candidate is re-planned only when its last gain could still be the
// round's best. The proposals are then confirmed by re-running the affected
// pairs exactly as the sweep ran them (its configuration, task ids, seeds).
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/experiment/spec.hpp"
#include "deixis/mapimport/landmarks.hpp"
#include "deixis/store/records.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::advise {

// --landmarks auto's options with a sign every metre of straight wall and 0.25 m between candidates.
inline mapimport::LandmarkOptions dense_candidates() {
  mapimport::LandmarkOptions o;
  o.sign_spacing_m = 1.0;
  o.min_separation_m = 0.25;
  return o;
}

struct Options {
  int add = 1;                           // landmarks to propose
  // Where candidates come from: door jambs, corners, and wall signs denser than
  // --landmarks auto places them (an imported map already has those).
  mapimport::LandmarkOptions candidates = dense_candidates();
  double separation_m = 0.5;             // m: a candidate this close to an existing landmark is not one
  // A candidate can help a pair only when the pair's goal centre sees it
  // (sight line, facing side) within goal radius + this distance (m): the
  // last command must be able to end in the goal by its new target.
  double reach_m = 3.0;
  // Scoring searches' budgets (the confirmation uses the sweep's own): a
  // prediction may miss a plan the sweep's budget would find, never invent one.
  std::uint64_t score_max_expansions = 1500;
  std::uint64_t score_max_plan_steps = 600000;
  int max_evaluations = 60;              // candidate evaluations at most (each re-plans its pairs)
  int threads = 0;                       // for the confirmation; 0 = all cores
};

// A pair of the sweep (one task): start x goal x primitive set x sweep point.
struct PairRef {
  std::string start, goal, primitive_set, sweep_point;
  bool operator==(const PairRef&) const = default;
  bool operator<(const PairRef& o) const;
};

struct PairResult {
  PairRef pair;
  std::string before;            // plan status in the sweep (found | no_plan | budget_exhausted | ...)
  int before_successes = 0, repetitions = 0;
  std::string addition;          // the proposal predicted to cover it ("" when none was)
  std::string after;             // plan status in the confirmation run ("" when not re-run)
  int after_successes = 0;
  bool covered_before = false, covered_after = false;
  std::string plan_after;        // the confirmed plan as text (approach:x,...)
};

struct Proposal {
  world::Landmark landmark;      // id add_<auto id>, label "Proposed: ..."
  int predicted = 0;             // pairs its evaluation predicted to cover (when it was chosen)
  int confirmed = 0;             // of the sweep's uncovered pairs, covered in the confirmation and predicted for it
};

struct Report {
  world::Environment env;        // the environment with the proposals added (name and everything else kept)
  std::vector<Proposal> proposals;
  std::vector<PairResult> pairs; // every uncovered pair, then covered pairs that were re-run
  int candidates = 0;            // automatic candidates kept (not near an existing landmark)
  int relevant = 0;              // of those, candidates relevant to at least one uncovered pair
  int evaluations = 0;           // candidate evaluations (CELF re-evaluations included)
  long replans = 0;              // pair searches run to score them
  int uncovered = 0;             // reachable pairs not covered in the sweep
  int predicted = 0;             // of those, predicted covered by the proposals
  int confirmed = 0;             // of those, covered in the confirmation run
  int regressions = 0;           // pairs covered in the sweep but not after the additions
  long rerun = 0;                // tasks re-run to confirm
  double wall_s = 0;             // s, the whole advice
  std::vector<std::string> log;  // what was tried, one line each
};

// `tasks`: the sweep's records (episodes loaded) of environment `env_index`
// of `spec`. Throws Error(bad_input) when the records do not belong to it.
Report advise(const experiment::Spec& spec, std::size_t env_index, const std::vector<store::TaskRecord>& tasks,
              const Options& opt);

// Writes DIR/NAME.yaml (validated first), DIR/NAME-advice.csv, DIR/NAME-advice.md
// and DIR/NAME-advice.svg (the map with the proposals marked). Returns the paths.
std::vector<std::string> write_report(const Report& r, const std::string& dir, const std::vector<std::string>& header);

}  // namespace deixis::advise
