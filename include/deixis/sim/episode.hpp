#pragma once
// The closed-loop episode: sensors -> tracker -> primitive -> mediator ->
// joint dynamics, once per control period, with exact swept-disc collision
// checks between. A Simulator holds only read-only references (World,
// profile, catalog) and may be shared across threads; all mutable state is
// per call.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/common/rng.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/robot/joint.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/sim/command.hpp"
#include "deixis/sensors/sonar.hpp"
#include "deixis/world/world.hpp"

namespace deixis::sim {

// How an execution ended.
enum class Outcome {
  reached,      // every command finished and the robot stopped inside the goal (or no goal given)
  missed_goal,  // every command finished, but the robot stopped outside the goal
  collision,    // the robot disc touched a wall or obstacle
  target_lost,  // the target was out of sight longer than the time-out
  stuck,        // no progress
  timeout,      // a command or the episode ran out of simulated time or steps
};
std::string_view to_string(Outcome o);

struct RobotState {
  double x = 0, y = 0;     // m, world frame (the simulator's, never the controller's)
  double heading = 0;      // rad, world frame: the base joint
  double heading_rate = 0; // rad/s
  double speed = 0;        // m/s, forward
  robot::JointState cam_left, cam_right, head;  // rad, relative to head / base
  double time = 0;         // s since the episode began (moving landmarks)
};
RobotState start_state(const world::Start& s);

struct TraceRow {
  double t;                            // s
  double x, y, heading;                // m, m, rad (world)
  double head_pan, cam_left, cam_right;// rad
  double speed;                        // m/s
  int command_index;
  bool target_seen;
  double target_x, target_y;           // m, true target position (for plots)
  double est_bearing, est_range;       // rad, m: the tracker's estimate
  double steer;                        // rad, mediator's steering relative to heading
  double nearest_sonar;                // m
};

struct CommandResult {
  Outcome outcome = Outcome::reached;  // reached: the command's termination test passed
  std::string detail;
  double duration = 0;       // s
  double path_length = 0;    // m
  double min_clearance = 1e9;// m, smallest gap between the robot disc and a wall
  std::uint64_t steps = 0;   // control periods
};

struct Options {
  bool noise = true;
  std::uint64_t seed = 0;
  bool trace = false;
  std::uint64_t max_steps = 200000;  // episode budget of control periods
  double max_time = 900.0;           // s, episode budget of simulated time
};

struct EpisodeResult {
  Outcome outcome = Outcome::reached;
  std::string detail;                 // human-readable reason
  int commands_completed = 0;
  double sim_time_s = 0;
  double path_length_m = 0;
  double min_clearance_m = 1e9;       // gap between disc and walls, m
  std::uint64_t steps = 0;
  RobotState final_state;
  std::vector<TraceRow> trace;        // when Options::trace
  std::vector<world::Vec2> command_starts;
};

// How the simulator's sonar ring reads the walls. indexed: from the wall
// index, and in runs without sonar noise only out to the range the mediator
// can tell apart (control::sonar_range_needed), with the same results.
// indexed_full: every reading to max_range (the reference that shows those
// results are the same). brute_force: every wall against every cone
// (benchmarks and tests).
enum class Sensing { indexed, indexed_full, brute_force };

class Simulator {
 public:
  Simulator(const world::World& w, const robot::RobotProfile& p, const primitives::Catalog& c,
            Sensing sensing = Sensing::indexed);

  // Throws std::invalid_argument for an unknown primitive or landmark, or a wrong landmark count.
  void check(const Command& c) const;
  // Runs one command from s (updated in place). rng == nullptr: noise off.
  CommandResult run_command(RobotState& s, const Command& c, Rng* rng, std::vector<TraceRow>* trace,
                            int command_index, std::uint64_t step_budget = 200000) const;
  // Runs commands in sequence from s; the goal (optional) decides reached vs missed_goal.
  EpisodeResult run(RobotState s, const std::vector<Command>& commands, const Options& opt,
                    const world::Goal* goal) const;

  const world::World& world() const { return world_; }
  const robot::RobotProfile& profile() const { return profile_; }
  const primitives::Catalog& catalog() const { return catalog_; }
  const sensors::SonarRing& sonar() const { return ring_; }
  double focal_px() const { return focal_px_; }  // the cameras' focal length in pixels, computed once

  // True target point of a command at time t (midpoint for two landmarks).
  world::Vec2 target_point(const std::vector<const world::Landmark*>& ls, double t) const;
  // Whether a camera at `from` sees every landmark of the command at time t (sight, range, side).
  bool in_sight(const std::vector<const world::Landmark*>& ls, world::Vec2 from, double t) const;

 private:
  const world::World& world_;
  robot::RobotProfile profile_;
  const primitives::Catalog& catalog_;
  sensors::SonarRing ring_;
  Sensing sensing_;
  double focal_px_;
  double speed_limit_;     // m/s: the fastest the mediator ever asks for
  double mediator_range_;  // m: readings past it do not change the mediator's choice at up to speed_limit_
};

}  // namespace deixis::sim
