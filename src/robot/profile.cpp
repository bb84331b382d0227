#include "deixis/robot/profile.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/error.hpp"

namespace deixis::robot {

RobotProfile crisman1993() {
  RobotProfile p;
  p.name = "crisman1993";
  p.description = "The robot of Crisman (1993): active stereo head on a base with a 24-sonar ring";
  p.camera_left = {50.0, deg2rad(90), deg2rad(-90), deg2rad(90)};
  p.camera_right = {50.0, deg2rad(90), deg2rad(-90), deg2rad(90)};
  p.head_pan = {10.0, deg2rad(60), deg2rad(-150), deg2rad(150)};
  p.base = {5.0, deg2rad(30), -1e9, 1e9};
  // Kept equal to catalog/robots/crisman1993.yaml (docs/paper-reproduction.md).
  p.max_accel = 6.0;
  p.mediator.lookahead = 0.5;
  p.mediator.side_distance = 0.3;
  p.mediator.target_gain = 6.0;
  p.mediator.corridor = 1;
  return p;
}

namespace {

struct Entry {
  ParamInfo info;
  std::function<double&(RobotProfile&)> ref;
  double scale = 1.0;  // file unit -> SI (degrees -> radians)
  double lo = -1e300, hi = 1e300;  // allowed range, in the file unit
  bool integer = false;
};

std::vector<Entry> make_entries() {
  std::vector<Entry> e;
  auto add = [&](std::string path, std::string unit, std::string help, std::function<double&(RobotProfile&)> ref,
                 double scale, double lo, double hi, bool integer = false) {
    e.push_back({{std::move(path), std::move(unit), std::move(help)}, std::move(ref), scale, lo, hi, integer});
  };
  const double D = kPi / 180.0;
  add("control_period", "s", "control period (one camera frame)", [](RobotProfile& p) -> double& { return p.control_period; }, 1, 1e-3, 10);
  add("max_speed", "m/s", "speed limit", [](RobotProfile& p) -> double& { return p.max_speed; }, 1, 1e-3, 100);
  add("max_accel", "m/s^2", "speed change limit", [](RobotProfile& p) -> double& { return p.max_accel; }, 1, 1e-3, 1000);
  add("radius", "m", "robot disc radius", [](RobotProfile& p) -> double& { return p.radius; }, 1, 1e-3, 10);
  add("stereo_baseline", "m", "distance between the cameras", [](RobotProfile& p) -> double& { return p.stereo_baseline; }, 1, 1e-3, 10);
  add("tracking_range", "m", "farthest trackable target", [](RobotProfile& p) -> double& { return p.tracking_range; }, 1, 0.1, 1e4);
  add("lost_timeout", "s", "time out of sight before the target counts as lost", [](RobotProfile& p) -> double& { return p.lost_timeout; }, 1, 0, 1e4);
  struct J { const char* name; Joint RobotProfile::*m; };
  for (J j : {J{"camera_left", &RobotProfile::camera_left}, J{"camera_right", &RobotProfile::camera_right},
              J{"head_pan", &RobotProfile::head_pan}, J{"base", &RobotProfile::base}}) {
    const std::string pre = std::string("joints.") + j.name + ".";
    auto m = j.m;
    add(pre + "rate", "1/s", "response rate", [m](RobotProfile& p) -> double& { return (p.*m).rate; }, 1, 1e-3, 1e4);
    add(pre + "max_velocity_deg", "deg/s", "velocity limit", [m](RobotProfile& p) -> double& { return (p.*m).max_velocity; }, D, 1e-3, 1e5);
    add(pre + "min_deg", "deg", "lower end of the range", [m](RobotProfile& p) -> double& { return (p.*m).min; }, D, -1e9, 1e9);
    add(pre + "max_deg", "deg", "upper end of the range", [m](RobotProfile& p) -> double& { return (p.*m).max; }, D, -1e9, 1e9);
  }
  add("camera.fov_deg", "deg", "horizontal field of view", [](RobotProfile& p) -> double& { return p.camera.fov; }, D, 1, 179);
  add("camera.pixel_noise", "px", "image position noise (std dev)", [](RobotProfile& p) -> double& { return p.camera.pixel_noise; }, 1, 0, 1e4);
  add("sonar.cone_deg", "deg", "cone width of each sensor", [](RobotProfile& p) -> double& { return p.sonar.cone; }, D, 0.1, 179);
  add("sonar.max_range_m", "m", "sonar maximum range", [](RobotProfile& p) -> double& { return p.sonar.max_range; }, 1, 0.1, 1e3);
  add("sonar.min_range_m", "m", "sonar minimum range", [](RobotProfile& p) -> double& { return p.sonar.min_range; }, 1, 0, 1e3);
  add("sonar.noise_m", "m", "reading noise (std dev)", [](RobotProfile& p) -> double& { return p.sonar.noise; }, 1, 0, 1e3);
  add("mediator.safety_distance_m", "m", "reading that blocks a steering direction", [](RobotProfile& p) -> double& { return p.mediator.safety_distance; }, 1, 0, 1e3);
  add("mediator.lookahead_s", "s", "blocking distance grows by speed times this", [](RobotProfile& p) -> double& { return p.mediator.lookahead; }, 1, 0, 100);
  add("mediator.side_distance_m", "m", "reading that blocks neighbouring directions", [](RobotProfile& p) -> double& { return p.mediator.side_distance; }, 1, 0, 1e3);
  add("mediator.speed_gain", "1/s", "speed per metre of free space ahead", [](RobotProfile& p) -> double& { return p.mediator.speed_gain; }, 1, 1e-3, 1e3);
  add("mediator.steering_step_deg", "deg", "steering resolution", [](RobotProfile& p) -> double& { return p.mediator.steering_step; }, D, 1, 180);
  add("mediator.min_speed", "m/s", "creeping speed", [](RobotProfile& p) -> double& { return p.mediator.min_speed; }, 1, 0, 100);
  add("mediator.target_gain", "1/s", "speed per metre to the stop distance", [](RobotProfile& p) -> double& { return p.mediator.target_gain; }, 1, 1e-3, 1e3);
  add("mediator.brake_fraction", "", "fraction of max_accel the braking law plans with", [](RobotProfile& p) -> double& { return p.mediator.brake_fraction; }, 1, 1e-3, 1);
  add("mediator.turn_slowdown", "", "0..1: weight of the cos(steering angle) slow-down", [](RobotProfile& p) -> double& { return p.mediator.turn_slowdown; }, 1, 0, 1);
  add("mediator.corridor_margin_m", "m", "corridor half-width beyond the radius", [](RobotProfile& p) -> double& { return p.mediator.corridor_margin; }, 1, 0, 100);
  add("mediator.vergence_fraction", "", "fraction of the cameras' velocity limit the closing speed may ask of vergence", [](RobotProfile& p) -> double& { return p.mediator.vergence_fraction; }, 1, 0, 10);
  add("tracker.range_tolerance", "", "relative spread of the ranges a stop needs", [](RobotProfile& p) -> double& { return p.tracker.range_tolerance; }, 1, 0, 10);
  add("tracker.converged_deg", "deg", "image offset within which the cameras count as converged", [](RobotProfile& p) -> double& { return p.tracker.converged; }, D, 1e-3, 90);
  return e;
}


const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = make_entries();
  return e;
}

const Entry* find(const std::string& path) {
  for (const auto& e : entries())
    if (e.info.path == path) return &e;
  return nullptr;
}

}  // namespace

const std::vector<ParamInfo>& params() {
  static const std::vector<ParamInfo> v = [] {
    std::vector<ParamInfo> out;
    for (const auto& e : entries()) out.push_back(e.info);
    out.push_back({"substeps", "", "integration sub-steps per control period (integer)"});
    out.push_back({"camera.pixels", "px", "horizontal resolution (integer)"});
    out.push_back({"sonar.count", "", "number of sonar sensors (integer)"});
    out.push_back({"mediator.turn_slowdown_goal", "", "1: slow down by the larger of the steering angle and the goal's bearing, 0: the steering angle (integer)"});
    out.push_back({"mediator.corridor", "", "1: block only echoes that can lie in the corridor, 0: any echo in the cone (integer)"});
    out.push_back({"tracker.servo_coupling", "", "1: servos coupled at the sub-step rate, 0: desired angles held per period (integer)"});
    out.push_back({"tracker.range_frames", "", "consecutive converged frames a stopping range must agree over (integer)"});
    return out;
  }();
  return v;
}

bool has_param(const std::string& path) {
  return find(path) != nullptr || path == "substeps" || path == "camera.pixels" || path == "sonar.count" ||
         path == "tracker.servo_coupling" || path == "tracker.range_frames" || path == "mediator.corridor" ||
         path == "mediator.turn_slowdown_goal";
}

void set_param(RobotProfile& p, const std::string& path, double value) {
  if (!std::isfinite(value)) throw bad_input(fmt::format("robot.{}: value must be finite", path));
  auto set_int = [&](int& field, int lo, int hi) {
    if (std::floor(value) != value || value < lo || value > hi)
      throw bad_input(fmt::format("robot.{}: must be a whole number in [{}, {}], got {}", path, lo, hi, value));
    field = static_cast<int>(value);
  };
  if (path == "substeps") return set_int(p.substeps, 1, kMaxSubsteps);
  if (path == "camera.pixels") return set_int(p.camera.pixels, 2, 100000);
  if (path == "sonar.count") return set_int(p.sonar.count, 1, 64);
  if (path == "tracker.servo_coupling") return set_int(p.tracker.servo_coupling, 0, 1);
  if (path == "mediator.corridor") return set_int(p.mediator.corridor, 0, 1);
  if (path == "mediator.turn_slowdown_goal") return set_int(p.mediator.turn_slowdown_goal, 0, 1);
  if (path == "tracker.range_frames") return set_int(p.tracker.range_frames, 1, kMaxRangeFrames);
  const Entry* e = find(path);
  if (!e) throw bad_input(fmt::format("unknown robot parameter 'robot.{}'", path));
  if (value < e->lo || value > e->hi)
    throw bad_input(fmt::format("robot.{}: {} is out of range [{}, {}] {}", path, value, e->lo, e->hi, e->info.unit));
  e->ref(p) = value * e->scale;
}

double get_param(const RobotProfile& p, const std::string& path) {
  if (path == "substeps") return p.substeps;
  if (path == "camera.pixels") return p.camera.pixels;
  if (path == "sonar.count") return p.sonar.count;
  if (path == "tracker.servo_coupling") return p.tracker.servo_coupling;
  if (path == "mediator.corridor") return p.mediator.corridor;
  if (path == "mediator.turn_slowdown_goal") return p.mediator.turn_slowdown_goal;
  if (path == "tracker.range_frames") return p.tracker.range_frames;
  const Entry* e = find(path);
  if (!e) throw bad_input(fmt::format("unknown robot parameter 'robot.{}'", path));
  RobotProfile copy = p;
  return e->ref(copy) / e->scale;
}

std::vector<std::pair<std::string, std::string>> check(const RobotProfile& p) {
  std::vector<std::pair<std::string, std::string>> out;
  struct J { const char* name; const Joint* j; };
  for (J j : {J{"camera_left", &p.camera_left}, J{"camera_right", &p.camera_right}, J{"head_pan", &p.head_pan},
              J{"base", &p.base}})
    if (!(j.j->min < j.j->max))
      out.emplace_back(fmt::format("joints.{}", j.name), "the range's min must be below its max");
  if (p.sonar.min_range >= p.sonar.max_range) out.emplace_back("sonar.min_range_m", "must be below sonar.max_range_m");
  return out;
}

}  // namespace deixis::robot
