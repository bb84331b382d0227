#pragma once
// The tracker of the paper's section 4.1: each camera pans to centre the
// target in its image, the head pans to face it (the camera pans become equal
// and opposite), and the target's bearing and range relative to the base come
// from the head and camera pans (range from stereo vergence). It knows only
// its images and its own joint angles; never world coordinates.
#include "deixis/robot/profile.hpp"
#include "deixis/sensors/camera.hpp"

namespace deixis::control {

struct TargetEstimate {
  bool valid = false;     // false until the target has been seen once
  double bearing = 0;     // rad, relative to the base heading (CCW positive): the gaze of the verged cameras
  double range = 0;       // m, from vergence; tracking_range when the rays do not converge
  double unseen_for = 0;  // s since both cameras last saw it
  // A range a primitive may stop on: both cameras converged on the target
  // (image offsets within tracker.converged_deg) for the last
  // tracker.range_frames frames, each range within tracker.range_tolerance
  // of the one before less the distance driven between. While the cameras still turn, triangulation can read
  // 0.02 m for one frame; a stop must not trust that.
  bool range_confirmed = false;
  double confirmed_range = 0;  // m, the latest of those ranges (valid when range_confirmed)
};

struct HeadAngles {
  double cam_left = 0, cam_right = 0;  // rad, relative to the head
  double head = 0;                     // rad, relative to the base
};

struct TrackerOutput {
  HeadAngles desired;
  TargetEstimate estimate;
};

class Tracker {
 public:
  // The operator points at a target: its rough bearing from the base (rad). Range unknown.
  void cue(double bearing, double tracking_range);
  // One control period: images from both cameras taken at `now`, joint angles, and
  // how far the base turned since the last update (rad, proprioception) and
  // how far it drove (m, odometry: a range agrees with the last one less this).
  TrackerOutput update(const robot::RobotProfile& p, const HeadAngles& now, const sensors::ImageObservation& left,
                       const sensors::ImageObservation& right, double base_turned, double dt, double moved = 0);
  const TargetEstimate& estimate() const { return est_; }

 private:
  TargetEstimate est_;
  bool seen_once_ = false;
  int n_ranges_ = 0;       // consecutive converged frames whose ranges agree
  double last_range_ = 0;  // m, the latest of them
};

}  // namespace deixis::control
