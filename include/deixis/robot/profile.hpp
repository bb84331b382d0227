#pragma once
// A robot profile (catalog/robots/NAME.yaml): geometry, joints, sensors and
// mediator of the paper's robot. Units: SI (m, s, rad); files use degrees
// where the key says _deg, and the loader converts.
#include <string>
#include <vector>

#include "deixis/common/angles.hpp"

namespace deixis::robot {

struct Joint {
  double rate = 5.0;          // 1/s: response rate of theta_d + (theta_0 - theta_d) exp(-rate t)
  double max_velocity = 0.5;  // rad/s, |d theta / dt| limit
  double min = -1e9;          // rad, range relative to the parent (base heading: unlimited)
  double max = 1e9;           // rad
};

enum class JointModel { first_order, critically_damped };
enum class SonarModel { exact, corners };

struct Camera {
  double fov = deg2rad(80);  // rad, full horizontal field of view
  int pixels = 512;          // horizontal resolution
  double pixel_noise = 0.5;  // pixels, std dev of the target's image position
};

struct Sonar {
  int count = 24;             // sensors evenly spaced around the base, the first facing forward
  double cone = deg2rad(30);  // rad, full cone width of each sensor
  double max_range = 6.0;     // m, readings beyond are reported as max_range
  double min_range = 0.05;    // m
  double noise = 0.02;        // m, std dev of each reading
  SonarModel model = SonarModel::exact;
};

struct Mediator {
  double safety_distance = 1.0;  // m: a sonar reading below this blocks its steering direction
  double lookahead = 1.0;        // s: ... plus the distance covered in this time at the current speed
  double side_distance = 0.45;   // m: readings below this block neighbouring directions too
  double speed_gain = 1.0;       // 1/s: speed <= gain * (nearest obstacle ahead - radius)
  double steering_step = deg2rad(30); // rad, the paper's 30 degree sonar resolution
  double min_speed = 0.05;       // m/s, creeping speed when turning hard or close to walls
  double target_gain = 2.0;      // 1/s: speed <= gain * (target range - stop distance)
  double brake_fraction = 0.75;  // of max_accel planned for braking: speed <= sqrt(2 * fraction * max_accel * distance left)
  double turn_slowdown = 1.0;    // 0..1: speed scaled by (1 - k + k cos(steering angle)) while the base turns
  int turn_slowdown_goal = 1;    // 1: the angle is the larger of the steering angle and the goal's bearing; 0: steering only
  // 0: a direction is blocked by any close reading in a cone containing it
  // (the earlier rule); 1: only by an echo that can lie in the robot's
  // corridor along it (each echo placed in its cone, or the half of it a
  // neighbouring sensor does not share when that one reads farther).
  int corridor = 0;
  double corridor_margin = 0.1;  // m: the corridor's half-width is radius + this
  // Close no faster than the cameras can verge: the vergence angle
  // atan(b/2 / r) turns at v (b/2) / (r^2 + b^2/4), held to this fraction
  // of the cameras' velocity limit (0: no limit). Matters within about 0.5 m.
  double vergence_fraction = 0.3;
};

// How the head's joints are coupled and when a stereo range is trusted (ours; docs/robot-model.md).
struct TrackerConfig {
  // 1: the servos run at the sub-step rate on the encoders of the joint
  // below (head on the camera pans, base on the head pan) and the cameras
  // hold their world gaze between frames; 0: every desired angle is held
  // for the whole control period (the earlier model).
  int servo_coupling = 1;
  int range_frames = 3;           // consecutive converged frames a range must agree over before a stop
  double range_tolerance = 0.05;  // relative spread allowed among those frames
  double converged = deg2rad(1.0);// rad: both images within this of centre count as converged
};
constexpr int kMaxRangeFrames = 32;  // the tracker's range history (profile bound of tracker.range_frames)
constexpr int kMaxSubsteps = 1000;   // profile bound of substeps

struct RobotProfile {
  std::string name = "robot";
  std::string description;
  double control_period = 0.1;  // s, one camera frame (the paper's 100 ms)
  int substeps = 10;            // integration sub-steps per control period
  double max_speed = 3.0;       // m/s
  double max_accel = 2.0;       // m/s^2, speed change limit
  double radius = 0.25;         // m, the robot disc
  JointModel joint_model = JointModel::first_order;
  Joint camera_left, camera_right;  // pan relative to the head
  Joint head_pan;                   // relative to the base
  Joint base;                       // the base heading (world frame)
  double stereo_baseline = 0.30;    // m, between the two cameras
  Camera camera;
  double tracking_range = 15.0;     // m, farthest a target can be tracked
  double lost_timeout = 1.0;        // s, target out of sight longer than this: the primitive fails
  Sonar sonar;
  Mediator mediator;
  TrackerConfig tracker;
};

// The paper's values (Crisman 1993), for tests and as the loader's defaults.
RobotProfile crisman1993();

// Numeric parameters by dotted path, as in files, sweeps and --param:
// "joints.head_pan.rate", "sonar.noise_m", "max_speed", "joints.base.max_velocity_deg".
// (Callers strip a leading "robot.".) Angles in the path's unit (_deg = degrees).
struct ParamInfo {
  std::string path;
  std::string unit;
  std::string help;
};
const std::vector<ParamInfo>& params();
// Throws std::invalid_argument naming the path (unknown, or value out of range).
void set_param(RobotProfile& p, const std::string& path, double value);
double get_param(const RobotProfile& p, const std::string& path);
bool has_param(const std::string& path);
// Consistency checks across fields; returns messages with their dotted paths.
std::vector<std::pair<std::string, std::string>> check(const RobotProfile& p);

}  // namespace deixis::robot
