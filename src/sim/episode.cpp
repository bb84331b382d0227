#include "deixis/sim/episode.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/control/mediator.hpp"
#include "deixis/control/tracker.hpp"
#include "deixis/sensors/camera.hpp"

namespace deixis::sim {

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::reached: return "reached";
    case Outcome::missed_goal: return "missed_goal";
    case Outcome::collision: return "collision";
    case Outcome::target_lost: return "target_lost";
    case Outcome::stuck: return "stuck";
    case Outcome::timeout: return "timeout";
  }
  return "unknown";
}

RobotState start_state(const world::Start& s) {
  RobotState r;
  r.x = s.at.x();
  r.y = s.at.y();
  r.heading = s.heading;
  return r;
}

Simulator::Simulator(const world::World& w, const robot::RobotProfile& p, const primitives::Catalog& c,
                     Sensing sensing)
    : world_(w),
      profile_(p),
      catalog_(c),
      ring_(p.sonar),
      sensing_(sensing),
      focal_px_(sensors::focal_px(p.camera)),
      speed_limit_(std::max(p.max_speed, p.mediator.min_speed)),
      mediator_range_(control::sonar_range_needed(p, speed_limit_)) {}

void Simulator::check(const Command& c) const {
  const auto* e = catalog_.find(c.primitive);
  if (!e) throw std::invalid_argument(fmt::format("unknown primitive '{}'", c.primitive));
  const int need = e->impl->landmark_count();
  if (static_cast<int>(c.landmarks.size()) != need)
    throw std::invalid_argument(fmt::format("{} takes {} landmark{}, got {}", c.primitive, need, need == 1 ? "" : "s",
                                            c.landmarks.size()));
  for (std::size_t i = 0; i < c.landmarks.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (c.landmarks[i] == c.landmarks[j])  // go_between:a+a is no "between"
        throw std::invalid_argument(fmt::format("{} takes {} different landmarks, got '{}' twice", c.primitive, need,
                                                c.landmarks[i]));
  for (const auto& l : c.landmarks)
    if (!world_.find_landmark(l))
      throw std::invalid_argument(fmt::format("unknown landmark '{}' in environment '{}'", l, world_.env().name));
}

world::Vec2 Simulator::target_point(const std::vector<const world::Landmark*>& ls, double t) const {
  world::Vec2 sum(0, 0);
  for (const auto* l : ls) sum += world::landmark_position(*l, t);
  return sum / static_cast<double>(ls.size());
}

bool Simulator::in_sight(const std::vector<const world::Landmark*>& ls, world::Vec2 from, double t) const {
  for (const auto* l : ls)
    if (!sensors::landmark_in_sight(world_, *l, world::landmark_position(*l, t), from, profile_.tracking_range))
      return false;
  return true;
}

namespace {

struct CameraSet {
  sensors::CameraPose left, right;
};

CameraSet camera_poses(const robot::RobotProfile& p, const RobotState& s) {
  const double h = s.heading + s.head.angle;
  const double ox = -std::sin(h) * p.stereo_baseline / 2, oy = std::cos(h) * p.stereo_baseline / 2;
  return {{s.x + ox, s.y + oy, h + s.cam_left.angle}, {s.x - ox, s.y - oy, h + s.cam_right.angle}};
}

// The image of a command's target: one landmark, or the mean of two (both must show).
sensors::ImageObservation look(const Simulator& sim, const std::vector<const world::Landmark*>& ls,
                               const sensors::CameraPose& cam, double t, Rng* rng) {
  const world::Vec2 from(cam.x, cam.y);
  if (!sim.in_sight(ls, from, t)) return {};
  const double f = sim.focal_px();
  if (ls.size() == 1) return sensors::observe(sim.profile().camera, f, cam, world::landmark_position(*ls[0], t), rng);
  double sum = 0;
  for (const auto* l : ls) {
    const auto o = sensors::observe(sim.profile().camera, f, cam, world::landmark_position(*l, t), rng);
    if (!o.seen) return {};
    sum += o.offset;
  }
  return {true, sum / static_cast<double>(ls.size())};
}

}  // namespace

// Long (about 200 lines): one command's control loop, per period sense
// (sonar, cameras), track, decide (the primitive and the mediator), act (the
// joints' sub-steps) and collide (swept disc), then its termination tests; the
// per-period state stays in locals of this one hot loop.
CommandResult Simulator::run_command(RobotState& s, const Command& cmd, Rng* rng, std::vector<TraceRow>* trace,
                                     int command_index, std::uint64_t step_budget) const {
  check(cmd);
  const auto& entry = *catalog_.find(cmd.primitive);
  const auto& prim = *entry.impl;
  std::vector<const world::Landmark*> ls;
  for (const auto& id : cmd.landmarks) ls.push_back(world_.find_landmark(id));

  const auto& P = profile_;
  const double dt = P.control_period;
  const int nsub = std::max(1, P.substeps);
  const double h = dt / nsub;
  const auto& walls = world_.walls();
  const robot::JointStepper cam_l(P.camera_left, P.joint_model, h), cam_r(P.camera_right, P.joint_model, h),
      head(P.head_pan, P.joint_model, h), base_joint(P.base, P.joint_model, h);

  CommandResult res;
  control::Tracker tracker;
  primitives::Memory mem;
  // The operator points at the target in the image: a rough bearing to start from.
  {
    const world::Vec2 tp = target_point(ls, s.time);
    tracker.cue(wrap_pi(std::atan2(tp.y() - s.y, tp.x() - s.x) - s.heading), P.tracking_range);
  }
  double prev_heading = s.heading;
  double travelled = 0, t_cmd = 0, prev_travelled = 0;
  bool braking = false, seen_once = false;
  int prefer_side = 0;
  double anchor_x = s.x, anchor_y = s.y, anchor_t = 0;
  sensors::SonarScan scan;
  geo::LocalWalls near_walls;  // the sonar's walls, refreshed as the robot moves
  // Sub-step positions for the collision refinement: sized by the profile's
  // substeps (a fixed 64 once silently dropped sub-steps past 63).
  std::vector<double> sub_x(nsub + 1), sub_y(nsub + 1);
  const bool coupled = P.tracker.servo_coupling != 0;
  // Without sonar noise only the mediator reads the scan (the trace records
  // its nearest reading), so it need not reach past what the mediator can
  // tell apart: the same choices for a third of the walls in a room.
  const bool short_scan = sensing_ == Sensing::indexed && !trace && (!rng || P.sonar.noise <= 0) &&
                          mediator_range_ < ring_.config().max_range;
  double v_des = 0;
  // The base joint and the translation over sub-step k toward heading `want`.
  auto substep_base = [&](RobotState& st, double want, int k) {
    robot::JointState base{st.heading, st.heading_rate};
    const double th_before = st.heading;
    base_joint.step(base, want);
    st.heading = base.angle;
    st.heading_rate = base.velocity;
    const double dv = std::clamp(v_des - st.speed, -P.max_accel * h, P.max_accel * h);
    const double v_mid = st.speed + 0.5 * dv;
    st.speed += dv;
    const double th_mid = 0.5 * (th_before + st.heading);
    st.x += v_mid * std::cos(th_mid) * h;
    st.y += v_mid * std::sin(th_mid) * h;
    travelled += std::abs(v_mid) * h;
    sub_x[k + 1] = st.x;
    sub_y[k + 1] = st.y;
  };
  constexpr double kClearCap = 0.5;  // m: clearance is measured exactly below this gap
  constexpr double kStuckTime = 8.0; // s without moving 0.25 m
  const double acquire_grace = 2.0;  // s the head may take to find a cued target

  auto finish = [&](Outcome o, std::string detail) {
    res.outcome = o;
    res.detail = std::move(detail);
    res.duration = t_cmd;
    res.path_length = travelled;
    return res;
  };

  for (;;) {
    if (res.steps >= step_budget) return finish(Outcome::timeout, "step budget exhausted");
    if (t_cmd >= entry.params.timeout)
      return finish(Outcome::timeout, fmt::format("{} did not finish within {:.0f} s", cmd.primitive, entry.params.timeout));

    // --- sense
    const CameraSet cams = camera_poses(P, s);
    const auto obs_l = look(*this, ls, cams.left, s.time, rng);
    const auto obs_r = look(*this, ls, cams.right, s.time, rng);
    // The short scan waits for the mediator (a braking or turning step does
    // not read the sonar). Above speed_limit_ its range would not hold: then
    // the whole scan, here.
    const bool short_now = short_scan && s.speed <= speed_limit_;
    if (!short_now) {
      if (sensing_ != Sensing::brute_force) ring_.scan(walls, near_walls, s.x, s.y, s.heading, scan);
      else ring_.scan_reference(walls.walls(), s.x, s.y, s.heading, scan);
      if (rng) ring_.add_noise(scan, *rng);
    }

    // --- track
    const control::HeadAngles now{s.cam_left.angle, s.cam_right.angle, s.head.angle};
    const auto tr = tracker.update(P, now, obs_l, obs_r, wrap_pi(s.heading - prev_heading), dt, travelled - prev_travelled);
    prev_heading = s.heading;
    prev_travelled = travelled;
    seen_once = seen_once || obs_l.seen || obs_r.seen;
    if (tr.estimate.unseen_for > P.lost_timeout + (seen_once ? 0.0 : acquire_grace))
      return finish(Outcome::target_lost, fmt::format("lost sight of {} for {:.1f} s", to_string(cmd), tr.estimate.unseen_for));

    // --- decide
    const primitives::Percept percept{tr.estimate, travelled, t_cmd, s.speed};
    const auto g = prim.guide(entry.params, percept, mem);
    braking = braking || g.done;
    double steer = 0;
    bool blocked = false;
    v_des = 0;
    if (braking) {
      steer = 0;
      v_des = 0;
    } else if (g.turn_in_place) {
      steer = g.goal_bearing;
    } else {
      control::MediatorInput mi;
      mi.goal_bearing = g.goal_bearing;
      mi.target_range = g.target_range;
      mi.stop_range = g.stop_range;
      mi.speed_cap = g.speed_cap;
      mi.prefer_side = prefer_side;
      mi.speed = s.speed;
      if (short_now) ring_.scan(walls, near_walls, s.x, s.y, s.heading, scan, mediator_range_);
      auto mo = control::mediate(P, ring_, scan, mi);
      if (mo.blocked && short_now) {  // boxed in: the most open direction reads every range
        ring_.scan(walls, s.x, s.y, s.heading, scan);
        mo = control::mediate(P, ring_, scan, mi);
      }
      steer = mo.steer;
      v_des = mo.speed;
      blocked = mo.blocked;
      if (mo.step != 0) prefer_side = mo.step > 0 ? 1 : -1;
      else prefer_side = 0;
    }
    if (trace) {
      const world::Vec2 tp = target_point(ls, s.time);
      trace->push_back({s.time, s.x, s.y, s.heading, s.head.angle, s.cam_left.angle, s.cam_right.angle, s.speed,
                        command_index, obs_l.seen && obs_r.seen, tp.x(), tp.y(), tr.estimate.bearing,
                        tr.estimate.range, steer, scan.nearest()});
    }
    if (braking && std::abs(s.speed) < 1e-3) {
      s.speed = 0;
      return finish(Outcome::reached, "");
    }

    // --- act: joints and base over one control period
    const double heading_des = s.heading + steer;
    const double x0 = s.x, y0 = s.y, th0 = s.heading, head0 = s.head.angle;
    // Coupled servos (tracker.servo_coupling): each reads the encoder of the
    // joint below at the sub-step rate - the head the camera pans, the base
    // the head pan (plus the mediator's avoidance offset) - and the cameras
    // hold the world gaze the last images gave. This is the cascade whose
    // rates' ordering decides smoothness (docs/stability.md).
    const bool follow_head = coupled && !braking && !blocked;
    const double steer_off = wrap_pi(steer - tr.estimate.bearing);
    const int ns = nsub;
    sub_x[0] = s.x;
    sub_y[0] = s.y;
    for (int k = 0; k < ns; ++k) {
      if (coupled) {
        const double turned = (s.head.angle - head0) + (s.heading - th0);
        const double cl = std::clamp(tr.desired.cam_left - turned, P.camera_left.min, P.camera_left.max);
        const double cr = std::clamp(tr.desired.cam_right - turned, P.camera_right.min, P.camera_right.max);
        const double hd = std::clamp(s.head.angle + 0.5 * (s.cam_left.angle + s.cam_right.angle), P.head_pan.min,
                                     P.head_pan.max);
        const double bd = follow_head ? s.heading + wrap_pi(s.head.angle + steer_off) : heading_des;
        cam_l.step(s.cam_left, cl);
        cam_r.step(s.cam_right, cr);
        head.step(s.head, hd);
        substep_base(s, bd, k);
      } else {
        cam_l.step(s.cam_left, tr.desired.cam_left);
        cam_r.step(s.cam_right, tr.desired.cam_right);
        head.step(s.head, tr.desired.head);
        substep_base(s, heading_des, k);
      }
    }
    s.time += dt;
    t_cmd += dt;
    ++res.steps;

    // --- collision on the swept disc: one query on the chord, refined per sub-step when close.
    const double chord = std::hypot(s.x - x0, s.y - y0);
    const double sag = 0.5 * chord * std::min(1.0, std::abs(s.heading - th0));  // bound on arc-chord distance
    const double cap = P.radius + sag + kClearCap;
    const double c_chord = walls.capsule_clearance(x0, y0, s.x, s.y, cap);
    double gap;
    if (c_chord < P.radius + sag + 1e-12) {
      double m = cap;
      for (int k = 0; k < ns; ++k)
        m = std::min(m, walls.capsule_clearance(sub_x[k], sub_y[k], sub_x[k + 1], sub_y[k + 1], P.radius + kClearCap));
      gap = m - P.radius;
      if (gap <= 0) {
        res.min_clearance = std::min(res.min_clearance, 0.0);
        return finish(Outcome::collision, fmt::format("collided at ({:.2f}, {:.2f}) during {}", s.x, s.y, to_string(cmd)));
      }
    } else if (c_chord < cap) {
      gap = c_chord - sag - P.radius;
    } else if (res.min_clearance > cap - P.radius) {
      // Nothing within cap of the chord, so the gap here is at least cap - radius: only a gap
      // below the smallest so far matters, so bound the search there (inf beyond).
      gap = walls.nearest_distance(s.x, s.y, res.min_clearance + P.radius) - P.radius;
    } else {
      gap = res.min_clearance;  // at least cap - radius here: no smaller
    }
    res.min_clearance = std::min(res.min_clearance, gap);

    // --- progress
    if (std::hypot(s.x - anchor_x, s.y - anchor_y) > 0.25) {
      anchor_x = s.x;
      anchor_y = s.y;
      anchor_t = t_cmd;
    } else if (!g.turn_in_place && !braking && t_cmd - anchor_t > kStuckTime) {
      return finish(Outcome::stuck, fmt::format("no progress for {:.0f} s at ({:.2f}, {:.2f}) during {}", kStuckTime,
                                                s.x, s.y, to_string(cmd)));
    }
  }
}

EpisodeResult Simulator::run(RobotState s, const std::vector<Command>& commands, const Options& opt,
                             const world::Goal* goal) const {
  EpisodeResult r;
  Rng rng(opt.seed);
  Rng* noise = opt.noise ? &rng : nullptr;
  const double t0 = s.time;
  for (size_t i = 0; i < commands.size(); ++i) {
    r.command_starts.emplace_back(s.x, s.y);
    // The episode's budgets bound each command: the steps left, and the
    // simulated time left as whole control periods.
    const std::uint64_t by_steps = opt.max_steps > r.steps ? opt.max_steps - r.steps : 0;
    const double time_left = opt.max_time - (s.time - t0);
    const double periods_left = time_left > 0 ? std::floor(time_left / profile_.control_period + 1e-9) : 0.0;
    const std::uint64_t by_time = periods_left < 1e18 ? static_cast<std::uint64_t>(periods_left) : by_steps;
    const std::uint64_t left = std::min(by_steps, by_time);
    const auto c = run_command(s, commands[i], noise, opt.trace ? &r.trace : nullptr, static_cast<int>(i), left);
    r.steps += c.steps;
    r.path_length_m += c.path_length;
    r.min_clearance_m = std::min(r.min_clearance_m, c.min_clearance);
    if (c.outcome == Outcome::timeout && c.steps >= left) {  // the episode's budget, not the command's time-out
      r.outcome = Outcome::timeout;
      r.detail = by_time < by_steps
                     ? fmt::format("episode exceeded its {:g} s of simulated time during command {} ({})", opt.max_time,
                                   i + 1, to_string(commands[i]))
                     : fmt::format("episode step budget exhausted ({} control periods) during command {} ({})",
                                   opt.max_steps, i + 1, to_string(commands[i]));
      r.final_state = s;
      r.sim_time_s = s.time - t0;
      return r;
    }
    if (c.outcome != Outcome::reached) {
      r.outcome = c.outcome;
      r.detail = fmt::format("command {} ({}): {}", i + 1, to_string(commands[i]), c.detail);
      r.final_state = s;
      r.sim_time_s = s.time - t0;
      return r;
    }
    ++r.commands_completed;
    if (s.time - t0 > opt.max_time) {
      r.outcome = Outcome::timeout;
      r.detail = fmt::format("episode exceeded its {:g} s of simulated time", opt.max_time);
      r.final_state = s;
      r.sim_time_s = s.time - t0;
      return r;
    }
  }
  r.final_state = s;
  r.sim_time_s = s.time - t0;
  if (goal) {
    const double d = std::hypot(s.x - goal->at.x(), s.y - goal->at.y());
    if (d > goal->radius) {
      r.outcome = Outcome::missed_goal;
      r.detail = fmt::format("stopped {:.2f} m from goal '{}' (radius {:.2f} m)", d, goal->id, goal->radius);
      return r;
    }
  }
  r.outcome = Outcome::reached;
  return r;
}

}  // namespace deixis::sim
