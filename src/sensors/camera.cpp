#include "deixis/sensors/camera.hpp"

#include <cmath>

#include "deixis/common/angles.hpp"

namespace deixis::sensors {

bool landmark_in_sight(const world::World& w, const world::Landmark& l, world::Vec2 pos, world::Vec2 from,
                       double tracking_range) {
  if ((pos - from).squaredNorm() > tracking_range * tracking_range) return false;
  if (!world::World::on_visible_side(l, pos, from)) return false;
  return w.line_of_sight(from, pos);
}

ImageObservation observe(const robot::Camera& cam, const CameraPose& pose, world::Vec2 target, Rng* rng) {
  const double true_off = wrap_pi(std::atan2(target.y() - pose.y, target.x() - pose.x) - pose.axis);
  const double half = cam.fov / 2;
  if (std::abs(true_off) > half) return {};
  const double f = (cam.pixels / 2.0) / std::tan(half);  // focal length in pixels
  double u = f * std::tan(true_off);
  if (rng) u += rng->normal(cam.pixel_noise);
  // Pixel centres at integers; the image spans [-pixels/2, pixels/2].
  u = std::round(u);
  if (std::abs(u) > cam.pixels / 2.0) return {};
  return {true, std::atan(u / f)};
}

}  // namespace deixis::sensors
