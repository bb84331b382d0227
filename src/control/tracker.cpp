#include "deixis/control/tracker.hpp"

#include <algorithm>
#include <cmath>

#include "deixis/common/angles.hpp"

namespace deixis::control {

void Tracker::cue(double bearing, double tracking_range) {
  est_ = {true, wrap_pi(bearing), tracking_range, 0.0, false, 0.0};
  seen_once_ = false;
  n_ranges_ = 0;
}

TrackerOutput Tracker::update(const robot::RobotProfile& p, const HeadAngles& now, const sensors::ImageObservation& left,
                              const sensors::ImageObservation& right, double base_turned, double dt,
                              double moved) {
  TrackerOutput out;
  // Whatever is not seen is carried by proprioception: the base turned under it.
  est_.bearing = wrap_pi(est_.bearing - base_turned);
  const double b = p.stereo_baseline;
  if (left.seen && right.seen) {
    const double dl = now.head + now.cam_left + left.offset;
    const double dr = now.head + now.cam_right + right.offset;
    // Cameras at (0, +-b/2) in the head frame, rotated into the base frame.
    const double ch = std::cos(now.head), sh = std::sin(now.head);
    const double lx = -sh * b / 2, ly = ch * b / 2, rx = sh * b / 2, ry = -ch * b / 2;
    const double ulx = std::cos(dl), uly = std::sin(dl), urx = std::cos(dr), ury = std::sin(dr);
    const double den = ulx * ury - uly * urx;  // cross(ul, ur)
    double range = p.tracking_range;
    double tx, ty;
    bool converged = false;
    if (std::abs(den) > 1e-9) {
      // l + s ul = r + t ur  ->  s = cross(r - l, ur) / cross(ul, ur)
      const double s = ((rx - lx) * ury - (ry - ly) * urx) / den;
      if (s > 0) {
        tx = lx + s * ulx;
        ty = ly + s * uly;
        range = std::hypot(tx, ty);
        converged = range <= p.tracking_range;
      }
    }
    est_.range = converged ? range : p.tracking_range;  // parallel rays: far away
    // The direction comes from the joint angles, as in the paper ("measured
    // from the pan of the robot head"): the gaze of the verged cameras. The
    // images drive only the camera loops, so the base follows the head and
    // the joint rates' ordering decides whether the loops settle smoothly
    // (docs/stability.md). Steering on the image rays instead would bypass
    // the head and hide the paper's stability finding.
    est_.bearing = wrap_pi(now.head + 0.5 * (now.cam_left + now.cam_right));
    est_.unseen_for = 0;
    est_.valid = true;
    seen_once_ = true;
    const bool centred = std::abs(left.offset) <= p.tracker.converged && std::abs(right.offset) <= p.tracker.converged;
    if (converged && centred) {
      const double expect = last_range_ - moved;
      const bool agrees = n_ranges_ > 0 && std::abs(range - expect) <= p.tracker.range_tolerance * std::max(range, expect);
      n_ranges_ = agrees ? std::min(n_ranges_ + 1, robot::kMaxRangeFrames) : 1;
      last_range_ = range;
      est_.range_confirmed = n_ranges_ >= std::clamp(p.tracker.range_frames, 1, robot::kMaxRangeFrames);
      est_.confirmed_range = range;
    } else {
      n_ranges_ = 0;
      est_.range_confirmed = false;
    }
  } else if (left.seen || right.seen) {
    // One image: the direction that camera gazes in, range held.
    est_.bearing = wrap_pi(now.head + (left.seen ? now.cam_left : now.cam_right));
    est_.unseen_for = 0;
    seen_once_ = true;
    n_ranges_ = 0;
    est_.range_confirmed = false;
  } else {
    est_.unseen_for += dt;
    n_ranges_ = 0;
    est_.range_confirmed = false;
  }
  // Cameras centre the target in their images; unseen, they gaze at the estimate.
  const double gaze_rel = wrap_pi(est_.bearing - now.head);
  out.desired.cam_left = left.seen ? now.cam_left + left.offset : gaze_rel;
  out.desired.cam_right = right.seen ? now.cam_right + right.offset : gaze_rel;
  out.desired.cam_left = std::clamp(out.desired.cam_left, p.camera_left.min, p.camera_left.max);
  out.desired.cam_right = std::clamp(out.desired.cam_right, p.camera_right.min, p.camera_right.max);
  // The head turns to face the target: the mean of the two camera pans goes to zero.
  out.desired.head = std::clamp(now.head + 0.5 * (out.desired.cam_left + out.desired.cam_right), p.head_pan.min,
                                p.head_pan.max);
  out.estimate = est_;
  return out;
}

}  // namespace deixis::control
