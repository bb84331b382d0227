#pragma once
// A pan camera of the stereo head: where a target appears in its image.
// The 2-D model of the paper: the image is one row of pixels; a target is seen
// when it is inside the field of view, within tracking range, on a clear sight
// line, and on the side its landmark faces. Its image position is quantized to
// whole pixels after additive Gaussian pixel noise.
#include "deixis/common/rng.hpp"
#include "deixis/robot/profile.hpp"
#include "deixis/world/world.hpp"

namespace deixis::sensors {

struct CameraPose {
  double x = 0, y = 0;  // m, optical centre, world frame
  double axis = 0;      // rad, optical axis direction, world frame
};

struct ImageObservation {
  bool seen = false;
  double offset = 0;  // rad, measured angle of the target from the optical axis (CCW positive)
};

// Geometric visibility of a landmark point from a camera (no field-of-view test).
bool landmark_in_sight(const world::World& w, const world::Landmark& l, world::Vec2 pos, world::Vec2 from,
                       double tracking_range);

// Observes a point target already known to be in sight. rng == nullptr: noise off.
ImageObservation observe(const robot::Camera& cam, const CameraPose& pose, world::Vec2 target, Rng* rng);

}  // namespace deixis::sensors
