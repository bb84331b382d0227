#pragma once
// A deictic primitive: a small controller goal for the mediator and a
// termination test, both computed from the tracker's estimate of its target
// (bearing and range relative to the base) and the robot's own odometry.
//
// Adding a primitive: one file here defining a class derived from Primitive,
// one line in registry.cpp, and an entry in catalog/primitives.yaml
// (docs/primitives.md).
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/common/angles.hpp"
#include "deixis/control/tracker.hpp"

namespace deixis::primitives {

// Parameters from catalog/primitives.yaml. Each primitive reads those it names in keys().
struct Params {
  double stop_distance = 1.0;  // m: approach ends this close to its target
  double clearance = 1.0;      // m: lateral distance kept when passing a landmark
  double overshoot = 1.0;      // m: go_between drives this far past the midpoint
  double tolerance = deg2rad(5);  // rad: face ends when the target is this close to straight ahead
  double timeout = 60.0;       // s: the command's budget of simulated time
};

// What the primitive sees each control period (no world coordinates).
struct Percept {
  control::TargetEstimate target;  // the tracked point (for go_between, the midpoint of its two landmarks)
  double travelled = 0;            // m, odometry since the command began
  double time = 0;                 // s since the command began
  double speed = 0;                // m/s, current forward speed
};

// Per-command memory a primitive may keep between periods.
struct Memory {
  int phase = 0;
  double mark = 0;
  double value = 0;
};

struct Guidance {
  double goal_bearing = 0;     // rad, relative to the base: where to head
  double target_range = 1e9;   // m: for the mediator's blocking rule
  double stop_range = 1e9;     // m still to drive before stopping (speed falls to 0 there)
  double speed_cap = 1e9;      // m/s
  bool turn_in_place = false;  // speed 0, only turn
  bool done = false;           // termination test passed: brake and end
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  virtual std::string_view name() const = 0;
  virtual std::string_view description() const = 0;
  virtual int landmark_count() const { return 1; }   // 2 for go_between
  virtual bool moves() const { return true; }        // false: only turns (useless toward a position goal)
  virtual std::vector<std::string> keys() const = 0;  // the Params it uses, as named in the catalog
  // The planner's model of a command (docs/planner.md): a command that ends
  // farther than end_radius (m) from its target point (the landmark, or the
  // midpoint of two), or that moves the robot farther than reach (m, straight
  // line), is not counted as done. Its lower bounds rest on both, so its
  // proofs hold. By default the target need only have been in sight near
  // the end (pass, go_between: a run-on past it).
  virtual double end_radius(const Params& p, double tracking_range) const {
    return tracking_range + std::max(p.clearance, p.overshoot) + kReachMargin;
  }
  // Start and end within a tracking range and a few metres of the target.
  double reach(const Params& p, double tracking_range) const {
    return tracking_range + std::max({p.stop_distance, 2 * p.clearance, p.overshoot}) + kReachMargin;
  }
  static constexpr double kReachMargin = 1.5;  // m: run-on after a pass, estimation error of the stop range
  virtual Guidance guide(const Params& p, const Percept& in, Memory& mem) const = 0;
};

// All registered primitives, by name.
const std::vector<const Primitive*>& registry();
const Primitive* find(std::string_view name);

}  // namespace deixis::primitives
