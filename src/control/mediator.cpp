#include "deixis/control/mediator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deixis/common/angles.hpp"

namespace deixis::control {

namespace {
// The mediator's own margins, named once: mediate() applies them and
// sonar_range_needed() bounds its thresholds by them.
constexpr double kHysteresis = 0.2;  // m the goal direction must be clearer by to be taken back
constexpr double kMoveOff = 0.1;     // m beyond the radius the body needs to move off along a direction
constexpr double kBodyMargin = 0.02; // m beyond the radius the body sweeps
constexpr double kCreepMargin = 0.1; // m beyond the radius the creep keeps from what is ahead
// An echo counts as a neighbour's own when it reads this much (m) nearer: past reading noise.
double echo_eps(double noise) { return 3 * noise + 0.01; }
// Sensor first + k of a ring of n, for first and k in [0, n): one compare
// instead of an integer division in the loops over a direction's sensors.
int ring_index(int first, int k, int n) {
  const int i = first + k;
  return i < n ? i : i - n;
}
// Readings of the sensors whose axes lie within `half` of direction a.
double min_reading_near(const sensors::SonarRing& ring, const sensors::SonarScan& scan, double a, double half) {
  double m = ring.config().max_range;
  int first, n;
  ring.sensors_within(a, half, first, n);
  for (int k = 0; k < n; ++k) m = std::min(m, scan.range[ring_index(first, k, scan.count)]);
  return m;
}
// Where the nearest echo of each sensor can lie: its cone, or the part a
// neighbour does not share when that neighbour reads farther (the paper's
// "interpolate between sensors"). Angles relative to the heading; one per
// sensor, r = max_range when it hears nothing.
struct Sector {
  double lo, hi, r;
};
void echo_sectors(const sensors::SonarRing& ring, const sensors::SonarScan& scan, Sector* out) {
  const int N = scan.count;
  const double half = ring.config().cone / 2, sp = 2 * kPi / N;
  const double eps = echo_eps(ring.config().noise);
  for (int i = 0; i < N; ++i) {
    const double r = scan.range[i];
    const double a = ring.sensor_angle(i);
    double lo = a - half, hi = a + half;
    if (N >= 3 && sp <= 2 * half) {
      if (scan.range[ring_index(i, 1, N)] > r + eps) hi = std::max(lo, a + sp - half);
      if (scan.range[ring_index(i, N - 1, N)] > r + eps) lo = std::min(hi, a - sp + half);
    }
    out[i] = {lo, hi, r};
  }
}
// Angular distance from direction a to the arc [lo, hi] (0 inside).
double arc_distance(double a, double lo, double hi) {
  const double mid = 0.5 * (lo + hi), w = 0.5 * (hi - lo);
  return std::max(0.0, std::abs(wrap_pi(a - mid)) - w);
}
}  // namespace

// Long (about 130 lines): the mediator's rules in the order they apply (the
// corridor test of echoes, the search for a clear direction nearest the
// goal's with its hysteresis, then the speed limits: free distance, braking,
// vergence, turning), each a short commented block over the same scan.
// sonar_range_needed (below) bounds every threshold a reading meets here: a
// new rule or constant must be counted there too (MediatorRange tests it).
MediatorOutput mediate(const robot::RobotProfile& p, const sensors::SonarRing& ring, const sensors::SonarScan& scan,
                       const MediatorInput& in) {
  const auto& m = p.mediator;
  const double step = m.steering_step;
  // An obstacle blocks only if it is nearer than the target (a target on a wall
  // stands in front of that wall).
  const double block_at = std::min(m.safety_distance + m.lookahead * in.speed, in.target_range - 0.3);
  Sector sec[sensors::kMaxSonars];
  if (m.corridor) echo_sectors(ring, scan, sec);
  const double half_w = p.radius + m.corridor_margin;
  // Distance along direction a to the nearest echo that can lie in the
  // corridor (half-width hw). For blocking only the sensors whose cones
  // contain a count (a subset of what the cone rule counts: it never blocks
  // where that rule would not, so doorways stay open). For speed, also every
  // echo within 90 deg that the body itself (radius + 2 cm) would sweep
  // into: a turning robot crept into a wall beside its forward cones.
  auto corridor_free = [&](double a, double wide, double hw) {
    double f = ring.config().max_range;
    int first, n;
    if (wide > 0) ring.sensors_within(a, wide, first, n);
    else ring.sensors_covering(a, first, n);
    for (int k = 0; k < n; ++k) {
      const Sector& e = sec[ring_index(first, k, scan.count)];
      if (e.r >= ring.config().max_range) continue;
      const double d = arc_distance(a, e.lo, e.hi);
      if (d >= kPi / 2) continue;
      if (d == 0) {  // inside the arc: sin 0 and cos 0 are exact
        if (0.0 >= hw) continue;
        f = std::min(f, e.r);
        continue;
      }
      // sin and cos only when the answer needs them: sin d >= d - d^3/6 and
      // cos d >= 1 - d^2/2 (1e-12 to spare for rounding; libm is within an
      // ulp) decide most echoes, the way the exact test would: f is the same
      // bit for bit.
      const double d2 = d * d;
      if (e.r * (d - d2 * d / 6) * (1 - 1e-12) >= hw) continue;  // e.r sin d >= hw: not in the corridor
      if (e.r * (1 - 0.5 * d2) * (1 - 1e-12) > f) continue;      // e.r cos d > f: f stays either way
      if (e.r * std::sin(d) >= hw) continue;
      f = std::min(f, e.r * std::cos(d));
    }
    return f;
  };
  const double body_w = p.radius + kBodyMargin;
  // Hysteresis: after stepping away last period, the goal direction must be
  // clear by 0.2 m more to be taken again (without it the choice flickered
  // between the goal and a step every period at a doorway, and the robot
  // dithered in place).
  auto clear = [&](double a, bool goal_dir) {
    const double hyst = goal_dir && in.prefer_side != 0 ? kHysteresis : 0.0;
    // ... and the body must have room to move off along a at all (else it
    // crawled toward a wall at ever lower speed and ended stuck).
    if (m.corridor)
      return corridor_free(a, 0, half_w) >= block_at + hyst && corridor_free(a, kPi / 2, body_w) >= p.radius + kMoveOff;
    int first, n;
    ring.sensors_covering(a, first, n);
    for (int k = 0; k < n; ++k)
      if (scan.range[ring_index(first, k, scan.count)] < block_at) return false;
    // Room for the body: nothing very close on either side of the direction.
    return min_reading_near(ring, scan, a, kPi / 4) >= std::min(m.side_distance, in.target_range - 0.1);
  };
  MediatorOutput out;
  const int kmax = static_cast<int>(std::floor(kPi / step + 1e-9));
  bool found = false;
  for (int k = 0; k <= kmax && !found; ++k) {
    const int first = in.prefer_side < 0 ? -1 : 1;
    for (int sgn : {first, -first}) {
      if (k == 0 && sgn != first) continue;
      const double a = wrap_pi(in.goal_bearing + sgn * k * step);
      if (clear(a, k == 0)) {
        out.steer = a;
        out.step = sgn * k;
        found = true;
        break;
      }
    }
  }
  if (!found) {
    // Boxed in: turn in place toward the most open direction.
    double best = -1;
    for (int i = 0; i < scan.count; ++i)
      if (scan.range[i] > best) best = scan.range[i], out.steer = wrap_pi(ring.sensor_angle(i));
    out.blocked = true;
    out.speed = 0;
    return out;
  }
  // Slower when closer: speed grows with the free distance ahead of the body.
  // Free distance in the cones of the chosen direction and of the current
  // heading (the base turns slowly, so it still moves along the latter).
  auto cone_reading = [&](double a) {
    int first, n;
    ring.sensors_covering(a, first, n);
    double r = ring.config().max_range;
    for (int k = 0; k < n; ++k) r = std::min(r, scan.range[ring_index(first, k, scan.count)]);
    return r;
  };
  const double ahead = m.corridor ? std::min(corridor_free(out.steer, 0, half_w), corridor_free(0.0, kPi / 2, body_w))
                                  : std::min(cone_reading(out.steer), cone_reading(0.0));
  double v = std::min(p.max_speed, m.speed_gain * std::max(0.0, ahead - p.radius));
  v = std::min(v, m.target_gain * std::max(0.0, in.stop_range));
  // ... and no faster than it can still brake in: v^2 = 2 a s, planned at 3/4
  // of max_accel since the speed trails its command by a control period.
  // With the linear law alone, at 3 m/s it reached the stop distance still
  // doing 2 m/s and coasted 0.3 to 1 m past it.
  v = std::min(v, std::sqrt(2 * m.brake_fraction * p.max_accel * std::max(0.0, in.stop_range)));
  v = std::min(v, in.speed_cap);
  if (m.vergence_fraction > 0 && in.target_range < 1e8) {
    // At the range it would reach braking from the current speed, so the
    // limit is met in time (the braking law plans at brake_fraction too).
    const double a_b = m.brake_fraction * p.max_accel;
    const double hb = p.stereo_baseline / 2;
    const double r = std::max(in.target_range - in.stop_range, in.target_range - in.speed * in.speed / (2 * a_b));
    const double w = std::min(p.camera_left.max_velocity, p.camera_right.max_velocity);
    v = std::min(v, m.vergence_fraction * w * (r * r + hb * hb) / hb);
  }
  // The base turns slowly (30 deg/s): hold speed back while the heading is far off.
  const double k = m.turn_slowdown;
  // The larger of the steering angle and the goal's bearing: with coupled
  // servos the base follows the head, and a target far behind must not be
  // driven away from while the head still turns to it (it was lost from
  // behind a doorway that way).
  const double off = m.turn_slowdown_goal ? std::max(std::abs(out.steer), std::abs(in.goal_bearing)) : std::abs(out.steer);
  v *= std::max(0.0, 1 - k + k * std::cos(std::min(off, kPi / 2)));
  // Creep the last centimetres, but never into what is ahead: the floor
  // ignored the sonar, so a robot turning in a pocket crept forward at
  // min_speed into the wall in front (0.1 m kept for reading noise).
  const double room = cone_reading(0.0) - p.radius - kCreepMargin;
  if (in.stop_range > 0.02) v = std::max(v, std::min(m.min_speed, m.speed_gain * std::max(0.0, room)));
  out.speed = std::max(0.0, v);
  return out;
}

// Every reading r enters mediate() through a threshold test or a saturating
// speed law, and every threshold is at most T0 below: clear()'s block_at plus
// the hysteresis, the body's room to move off, side_distance, and the free
// distances ahead at which the speed law and the creep reach their caps. A
// corridor counts an echo as r cos d where r sin d < hw, so an echo at
// sqrt(T0^2 + hw^2) or beyond counts T0 or more there; the echo sectors
// compare a neighbour against r + eps, which decides the same for any
// neighbour reading past that range plus eps. So readings past the result
// can change only values that are compared against thresholds they already
// clear. The 0.05 m covers the rounding of those comparisons many times over.
double sonar_range_needed(const robot::RobotProfile& p, double speed_limit) {
  const auto& m = p.mediator;
  if (!(m.speed_gain >= 0) || !(speed_limit >= 0)) return std::numeric_limits<double>::infinity();
  double t0 = std::max({m.safety_distance + std::max(0.0, m.lookahead) * speed_limit + kHysteresis, p.radius + kMoveOff,
                        m.side_distance, 0.0});
  if (m.speed_gain > 0)
    t0 = std::max({t0, p.radius + p.max_speed / m.speed_gain, p.radius + kCreepMargin + m.min_speed / m.speed_gain});
  t0 += 0.05;
  if (!m.corridor) return t0;
  const double hw = std::max(p.radius + m.corridor_margin, p.radius + kBodyMargin);
  const double eps = echo_eps(p.sonar.noise);
  return std::sqrt(t0 * t0 + hw * hw) + eps + 0.05;
}

}  // namespace deixis::control
