#include "deixis/paper/reproduce.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/diagnostic.hpp"
#include "deixis/experiment/overrides.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/render/svg_map.hpp"

namespace deixis::paper {

bool Report::all_hold() const {
  return std::all_of(claims.begin(), claims.end(), [](const Claim& c) { return c.holds; });
}

namespace {

constexpr double kTargetX = 10, kTargetY = 7;
const double kInitialBearingDeg = rad2deg(std::atan2(7.0, 10.0));  // 34.99 deg
constexpr double kBand = 0.5;  // deg, reversal hysteresis (docs/stability.md)

}  // namespace

std::string figure6_field_yaml(const std::string& name, const std::vector<Crate>& crates, bool occludes) {
  const double L = std::hypot(kTargetX, kTargetY), ux = kTargetX / L, uy = kTargetY / L, nx = -uy, ny = ux;
  std::string s = fmt::format(
      "# Generated (src/paper/reproduce.cpp): the paper's Figure 6 kind of field.\nname: {}\n"
      "boundary: [[-8, -10], [22, -10], [22, 14], [-8, 14]]\nobstacles:\n",
      name);
  int i = 0;
  for (const auto& c : crates) {
    const double w = 1.4, h = 1.2;
    // Left of the line the nearest corner is the box's bottom-right, right of it the top-left.
    const double px = c.along * ux + c.side * c.offset * nx, py = c.along * uy + c.side * c.offset * ny;
    const double x0 = c.side > 0 ? px - w : px, y0 = c.side > 0 ? py : py - h;
    s += fmt::format("  - id: crate_{}\n    polygon: [[{:.3f}, {:.3f}], [{:.3f}, {:.3f}], [{:.3f}, {:.3f}], [{:.3f}, {:.3f}]]\n"
                     "    occludes: {}\n",
                     ++i, x0, y0, x0 + w, y0, x0 + w, y0 + h, x0, y0 + h, occludes ? "true" : "false");
  }
  s += "landmarks:\n  - id: target\n    at: [10, 7]\nstarts:\n  - id: origin\n    at: [0, 0]\n    heading: 0\n"
       "goals:\n  - id: at_target\n    at: [10, 7]\n    radius: 1.5\n";
  return s;
}

std::string moving_field_yaml(const std::string& name, double at_x, double at_y, const std::string& motion_yaml) {
  return fmt::format(
      "# Generated (src/paper/reproduce.cpp): the paper's Figure 7 kind of field.\nname: {}\n"
      "boundary: [[-8, -10], [22, -10], [22, 14], [-8, 14]]\nobstacles: []\nlandmarks:\n  - id: target\n"
      "    at: [{}, {}]\n    motion: {}\nstarts:\n  - id: origin\n    at: [0, 0]\n    heading: 0\ngoals: []\n",
      name, at_x, at_y, motion_yaml);
}

namespace {

using Overrides = std::vector<std::pair<std::string, double>>;

struct Field {
  std::string name;
  std::unique_ptr<world::World> world;
};

struct Ctx {
  const Options& opt;
  robot::RobotProfile robot;
  primitives::Catalog catalog;
  std::string path(const std::string& rel) const { return opt.source_dir + "/" + rel; }
};

Field field_from_file(const Ctx& c, const std::string& rel) {
  auto env = load::load_environment(c.path(rel));
  std::string name = env.name;
  return {name, std::make_unique<world::World>(std::move(env))};
}

Field field_from_text(const std::string& name, const std::string& text) {
  auto chk = load::check_environment_text(text, name + ".yaml");
  if (!chk.env) throw InputError(std::move(chk.problems));
  return {name, std::make_unique<world::World>(std::move(*chk.env))};
}

struct Episode {
  sim::EpisodeResult r;
  double stop_distance = 1.0;
};

Episode run(const Ctx& c, const Field& f, const std::string& commands, const Overrides& ov, bool noise,
            std::uint64_t seed, bool corners = false, bool damped = false) {
  auto robot = c.robot;
  auto cat = c.catalog;
  for (const auto& [k, v] : ov) experiment::apply_override(robot, cat, k, v);
  if (corners) robot.sonar.model = robot::SonarModel::corners;
  if (damped) robot.joint_model = robot::JointModel::critically_damped;
  const sim::Simulator sim(*f.world, robot, cat);
  std::string err;
  const auto cmds = sim::parse_commands(commands, &err);
  if (!cmds) throw std::invalid_argument(err);
  const auto* s = f.world->env().find_start("origin");
  if (!s) throw std::invalid_argument(fmt::format("{}: no start 'origin'", f.name));
  sim::Options o;
  o.noise = noise;
  o.seed = seed;
  o.trace = true;
  return {sim.run(sim::start_state(*s), *cmds, o, nullptr), cat.find("approach")->params.stop_distance};
}

std::string run_name(bool noise, std::uint64_t seed) { return noise ? fmt::format("seed {}", seed) : "noise off"; }

// The Figure 4-6 measures of one approach of the stationary target.
struct Fig6 {
  bool reached = false, collided = false;
  double time = 0, min_clear = 0, path = 0;
  double mean_sum = 0;          // deg, mean |cam_left + cam_right| from 1.5 s to arrival, target in sight
  double head_peak = 0;         // deg, largest head pan
  double head_late = 0;         // deg, largest |head pan| from 1.5 s on
  double min_cruise_speed = 0;  // m/s, between first reaching 1 m/s and the last 1.5 m before the stop
  double max_turn_rate = 0;     // deg/s, of the heading between frames
  double end_left = 0, end_right = 0;  // deg
  std::string outcome;
};

Fig6 measure6(const Episode& e) {
  Fig6 m;
  const auto& r = e.r;
  m.outcome = std::string(sim::to_string(r.outcome));
  m.reached = r.outcome == sim::Outcome::reached;
  m.collided = r.outcome == sim::Outcome::collision;
  m.time = r.sim_time_s;
  m.min_clear = r.min_clearance_m;
  m.path = r.path_length_m;
  double sum = 0;
  int n = 0;
  bool cruising = false;
  m.min_cruise_speed = 1e9;
  for (size_t i = 0; i < r.trace.size(); ++i) {
    const auto& row = r.trace[i];
    const double hp = rad2deg(row.head_pan);
    m.head_peak = std::max(m.head_peak, hp);
    if (row.t >= 1.5 - 1e-9) {
      m.head_late = std::max(m.head_late, std::abs(hp));
      if (row.target_seen) sum += std::abs(rad2deg(row.cam_left + row.cam_right)), ++n;
    }
    const double d = std::hypot(row.x - row.target_x, row.y - row.target_y);
    if (row.speed >= 1.0) cruising = true;
    if (cruising && d > e.stop_distance + 1.5) m.min_cruise_speed = std::min(m.min_cruise_speed, row.speed);
    if (i > 0)
      m.max_turn_rate = std::max(m.max_turn_rate, std::abs(rad2deg(wrap_pi(row.heading - r.trace[i - 1].heading))) /
                                                      (row.t - r.trace[i - 1].t));
  }
  if (m.min_cruise_speed > 1e8) m.min_cruise_speed = 0;
  m.mean_sum = n ? sum / n : 1e9;
  if (!r.trace.empty()) {
    m.end_left = rad2deg(r.trace.back().cam_left);
    m.end_right = rad2deg(r.trace.back().cam_right);
  }
  return m;
}

std::string fmt_list(const std::vector<double>& v, const char* f) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format(fmt::runtime(f), v[i]);
  return s;
}

// --- SVG line charts -------------------------------------------------------

std::string line_chart(const std::string& title, const std::string& xl, const std::string& yl,
                       const std::vector<Series>& series, const std::vector<std::pair<double, std::string>>& hlines = {}) {
  const double W = 640, H = 300, L = 60, R = 150, T = 30, B = 45;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (auto [x, y] : s.xy) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  for (const auto& [y, _] : hlines) y0 = std::min(y0, y), y1 = std::max(y1, y);
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"};
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"18\" font-size=\"13\">{}</text>\n",
      W, H, W, H, L, render::xml_escape(title));
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", L, T,
                   W - L - R, H - T - B);
  for (int k = 0; k <= 4; ++k) {
    const double xv = x0 + k * (x1 - x0) / 4, yv = y0 + k * (y1 - y0) / 4;
    s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:.3g}</text>\n", X(xv), H - B + 14, xv);
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.3g}</text>\n", L - 4, Y(yv) + 4, yv);
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (L + W - R) / 2, H - 8,
                   render::xml_escape(xl));
  s += fmt::format("<text x=\"14\" y=\"{:.1f}\" transform=\"rotate(-90 14 {:.1f})\" text-anchor=\"middle\">{}</text>\n",
                   (T + H - B) / 2, (T + H - B) / 2, render::xml_escape(yl));
  for (const auto& [y, label] : hlines)
    s += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#aaa\" stroke-dasharray=\"4 3\"/>"
                     "<text x=\"{}\" y=\"{:.1f}\" fill=\"#777\">{}</text>\n",
                     L, W - R, Y(y), Y(y), W - R + 4, Y(y) + 4, render::xml_escape(label));
  for (size_t i = 0; i < series.size(); ++i) {
    const char* c = colors[i % 8];
    std::string pts;
    for (auto [x, y] : series[i].xy) pts += fmt::format("{:.1f},{:.1f} ", X(x), Y(y));
    s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" points=\"{}\"/>\n", c, pts);
    s += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"/>"
                     "<text x=\"{}\" y=\"{}\">{}</text>\n",
                     W - R + 8, W - R + 24, T + 16 * i + 8, T + 16 * i + 8, c, W - R + 28, T + 16 * i + 12,
                     render::xml_escape(series[i].name));
  }
  return s + "</svg>\n";
}

std::string path_figure(const Field& f, const std::vector<std::pair<std::string, const sim::EpisodeResult*>>& runs,
                        bool with_target_track) {
  std::vector<render::SvgPath> paths;
  static const char* colors[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};
  for (size_t i = 0; i < runs.size(); ++i) {
    render::SvgPath p;
    for (const auto& row : runs[i].second->trace) p.points.emplace_back(row.x, row.y);
    p.color = colors[i % 4];
    paths.push_back(std::move(p));
    if (with_target_track && i == 0) {
      render::SvgPath t;
      for (size_t k = 0; k < runs[i].second->trace.size(); k += 5) {
        const auto& row = runs[i].second->trace[k];
        t.markers.emplace_back(row.target_x, row.target_y);
        t.marker_titles.push_back(fmt::format("target at {:.1f} s", row.t));
      }
      t.color = "#555";
      t.width_px = 0;
      paths.push_back(std::move(t));
    }
  }
  render::SvgMapOptions o;
  o.width_px = 640;
  o.labels = false;
  return render::svg_map(f.world->env(), o, paths);
}

Series trace_series(const std::string& name, const sim::EpisodeResult& r, double sim::TraceRow::*field) {
  Series s{name, {}};
  for (const auto& row : r.trace) s.xy.emplace_back(row.t, rad2deg(row.*field));
  return s;
}

}  // namespace

Options default_options(const std::string& source_dir) {
  Options o;
  o.source_dir = source_dir;
  o.figure6_fields = {{"fig6_crates_a", figure6_field_yaml("fig6_crates_a", {{3.8, 0.75, 1}, {7.5, 1.1, -1}})},
                      {"fig6_crates_b", figure6_field_yaml("fig6_crates_b", {{5.5, 0.8, 1}, {8.5, 0.6, 1}})}};
  o.figure7_fields = {
      {"fig7_polyline", moving_field_yaml("fig7_polyline", 10, 7, "{type: polyline, path: [[12, 2], [9, -3]], speed: 1.0}")},
      {"fig7_spiral_ccw",
       moving_field_yaml("fig7_spiral_ccw", 9, 6, "{type: spiral, center: [9, 1], end: [4, -1], duration_s: 15, direction: ccw}")}};
  return o;
}

Report reproduce(const Options& opt) {
  Ctx c{opt, load::load_robot(opt.source_dir + "/" + opt.robot),
        load::load_primitive_catalog(opt.source_dir + "/catalog/primitives.yaml")};
  Report rep;

  // ---------------------------------------------------------------- Figure 4-6
  std::vector<Field> fields6;
  fields6.push_back(field_from_file(c, "environments/crisman1993_open_field.yaml"));
  for (const auto& [name, text] : opt.figure6_fields) fields6.push_back(field_from_text(name, text));
  struct RunKey {
    bool noise;
    std::uint64_t seed;
  };
  const RunKey keys[] = {{false, 1}, {true, 1}, {true, 2}, {true, 3}};

  std::vector<std::string> t_all, clear_all, smooth_all, sum_all, head_all, corner_all;
  bool arrival_ok = true, smooth_ok = true, sum_ok = true, head_ok = true, corners_ok = true;
  const double base_limit = rad2deg(c.robot.base.max_velocity);
  Episode fig6_nominal;
  for (const auto& f : fields6) {
    std::vector<double> times, sums, peaks, lates, clears;
    for (const auto& k : keys) {
      const auto e = run(c, f, "approach:target", {}, k.noise, k.seed);
      const auto m = measure6(e);
      if (&f == &fields6.front() && !k.noise) fig6_nominal = e;
      arrival_ok = arrival_ok && m.reached && !m.collided && m.min_clear > 0 && m.time >= 3.6 - 1e-9 && m.time <= 5.4 + 1e-9;
      smooth_ok = smooth_ok && m.reached && m.min_cruise_speed >= 1.0 && m.max_turn_rate <= base_limit + 1e-6;
      sum_ok = sum_ok && m.mean_sum <= 3.0;
      head_ok = head_ok && m.head_peak < kInitialBearingDeg && m.head_late <= 5.0;
      times.push_back(m.time);
      sums.push_back(m.mean_sum);
      peaks.push_back(m.head_peak);
      lates.push_back(m.head_late);
      clears.push_back(m.min_clear);
      if (m.outcome != "reached") t_all.push_back(fmt::format("{} {}: {}", f.name, run_name(k.noise, k.seed), m.outcome));
      smooth_all.push_back(fmt::format("{:.2f}", m.min_cruise_speed));
      (void)m.max_turn_rate;
    }
    t_all.push_back(fmt::format("{}: {} s (clearance {} m)", f.name, fmt_list(times, "{:.1f}"), fmt_list(clears, "{:.2f}")));
    sum_all.push_back(fmt::format("{}: {}", f.name, fmt_list(sums, "{:.2f}")));
    head_all.push_back(fmt::format("{}: peak {}, then at most {}", f.name, fmt_list(peaks, "{:.1f}"), fmt_list(lates, "{:.1f}")));
    // The paper's corner sonar (4.4.2) on the same run.
    std::vector<double> ct;
    for (const auto& k : keys) {
      const auto m = measure6(run(c, f, "approach:target", {}, k.noise, k.seed, true));
      corners_ok = corners_ok && m.reached && m.min_clear > 0 && m.time >= 3.6 - 1e-9 && m.time <= 5.4 + 1e-9;
      ct.push_back(m.time);
      if (m.outcome != "reached") corner_all.push_back(fmt::format("{} {}: {}", f.name, run_name(k.noise, k.seed), m.outcome));
    }
    corner_all.push_back(fmt::format("{}: {} s", f.name, fmt_list(ct, "{:.1f}")));
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "; " : "") + v[i];
    return s;
  };
  const std::string runs_note = " (each field: noise off and seeds 1-3)";
  rep.claims.push_back({"fig6.arrival", "4.5, Fig. 4, 6", "the stationary target at (10, 7) is reached without collision",
                        "about 4.5 s, no collision", join(t_all) + runs_note, "reached, no collision, 3.6-5.4 s",
                        "7.6 s on crisman1993_open_field; 6.4 s with two low crates; 5.4 s with no obstacles", arrival_ok});
  rep.claims.push_back({"fig6.smooth", "4.5, Fig. 6", "smooth forward trajectories (nonholonomic)", "smooth, no stop",
                        fmt::format("lowest cruising speed {} m/s; heading rate within the base's {:.0f} deg/s", join(smooth_all), base_limit),
                        "never below 1 m/s between reaching 1 m/s and the last 1.5 m; heading rate <= base limit",
                        "not measured", smooth_ok});
  rep.claims.push_back({"fig4.equal_opposite", "4.5, Fig. 4", "camera pans equal in magnitude and opposite in sign from about 1 s",
                        "|left + right| about 0", join(sum_all) + " deg" + runs_note,
                        "mean |left + right| <= 3 deg from 1.5 s to arrival", "7-9.5 deg", sum_ok});
  rep.claims.push_back({"fig5.head", "4.5, Fig. 5", "head pan never reaches the 40 deg bearing; zero from about 1 s",
                        "peak below 40 deg, then 0", join(head_all) + " deg",
                        fmt::format("peak below the initial bearing ({:.1f} deg); |head pan| <= 5 deg from 1.5 s", kInitialBearingDeg),
                        "peak 25.5 deg, then -28..+34 deg on the obstacle run", head_ok});
  rep.claims.push_back({"sonar.corners", "4.4.2", "sonar simulated from the polygon corners", "the Fig. 6 result",
                        join(corner_all) + runs_note, "as fig6.arrival, with sonar.model: corners",
                        "target_lost at 4.1 s", corners_ok});

  // Vergence at arrival: approach run to the target itself, as the paper's run.
  {
    const auto& f = fields6.front();
    const auto e = run(c, f, "approach:target", {{"primitives.approach.stop_distance_m", 0.05}}, false, 1);
    const double d60 = c.robot.stereo_baseline / 2 / std::tan(deg2rad(60));
    double l = 0, r = 0, t = -1;
    for (const auto& row : e.r.trace)
      if (std::hypot(row.x - row.target_x, row.y - row.target_y) <= d60) {
        l = rad2deg(row.cam_left), r = rad2deg(row.cam_right), t = row.t;
        break;
      }
    const bool ok = t > 0 && std::abs(-l - 60) <= 10 && std::abs(r - 60) <= 10;
    rep.claims.push_back({"fig4.verged", "4.5, Fig. 4", "verged at -60 / +60 deg on arrival (run to the target)",
                          "-60 / +60 deg",
                          t > 0 ? fmt::format("{:.1f} / {:+.1f} deg at {:.1f} s, {:.3f} m from the target (then {})", l, r, t, d60,
                                              sim::to_string(e.r.outcome))
                                : "never came within that distance",
                          fmt::format("60 +- 10 deg each when the robot first comes within {:.3f} m (b/2 / tan 60)", d60),
                          "+-8.4 deg at the 1 m stop (and 27 deg at 0.09 m: the cameras could not keep up)", ok});
    Figure fig{"fig4_pans_to_target", "Camera pans, approach run to the target (cf. Fig. 4)", "t (s)", "deg", ""};
    fig.svg = line_chart(fig.title, "time (s)", "pan (deg)",
                         {trace_series("left camera", e.r, &sim::TraceRow::cam_left),
                          trace_series("right camera", e.r, &sim::TraceRow::cam_right)},
                         {{60, "+60"}, {-60, "-60"}});
    rep.figures.push_back(std::move(fig));
  }
  // Figures 4-6 of the nominal run.
  {
    const auto& e = fig6_nominal.r;
    Series sum{"left + right", {}};
    for (const auto& row : e.trace) sum.xy.emplace_back(row.t, rad2deg(row.cam_left + row.cam_right));
    rep.figures.push_back({"fig4_pans", "Camera pans against time, crisman1993_open_field (cf. Fig. 4)", "", "",
                           line_chart("Camera pans, Figure 6 run (cf. Fig. 4)", "time (s)", "pan (deg)",
                                      {trace_series("left camera", e, &sim::TraceRow::cam_left),
                                       trace_series("right camera", e, &sim::TraceRow::cam_right), sum})});
    rep.figures.push_back({"fig5_head", "Head pan against time (cf. Fig. 5)", "", "",
                           line_chart("Head pan, Figure 6 run (cf. Fig. 5)", "time (s)", "head pan (deg)",
                                      {trace_series("head pan", e, &sim::TraceRow::head_pan)},
                                      {{kInitialBearingDeg, "initial bearing"}, {5, "+5"}, {-5, "-5"}})});
    std::vector<std::pair<std::string, const sim::EpisodeResult*>> runs{{"noise off", &e}};
    rep.figures.push_back({"fig6_path", "Path of the robot (cf. Fig. 6)", "", "", path_figure(fields6.front(), runs, false)});
    for (size_t i = 1; i < fields6.size(); ++i) {
      const auto extra = run(c, fields6[i], "approach:target", {}, false, 1);
      std::vector<std::pair<std::string, const sim::EpisodeResult*>> rr{{"noise off", &extra.r}};
      rep.figures.push_back({"fig6_path_" + fields6[i].name, "Path on " + fields6[i].name, "", "",
                             path_figure(fields6[i], rr, false)});
    }
  }

  // ---------------------------------------------------------------- Figure 7
  {
    std::vector<Field> fields7;
    fields7.push_back(field_from_file(c, "environments/crisman1993_moving_target.yaml"));
    for (const auto& [name, text] : opt.figure7_fields) fields7.push_back(field_from_text(name, text));
    bool ok = true;
    std::vector<std::string> parts;
    for (const auto& f : fields7) {
      const auto* target = f.world->env().find_landmark("target");
      std::vector<double> closest;
      for (const auto& k : keys) {
        const auto e = run(c, f, "approach:target", {}, k.noise, k.seed);
        double best = 1e9;
        for (const auto& row : e.r.trace) {
          const auto a = world::landmark_position(*target, row.t), b = world::landmark_position(*target, row.t + 0.1);
          if ((a - b).norm() < 1e-6) continue;  // at rest: no longer an interception
          best = std::min(best, std::hypot(row.x - row.target_x, row.y - row.target_y));
        }
        const bool fine = e.r.outcome != sim::Outcome::collision && e.r.outcome != sim::Outcome::target_lost;
        ok = ok && fine && best <= 1.25;
        closest.push_back(best);
        if (!fine) parts.push_back(fmt::format("{} {}: {}", f.name, run_name(k.noise, k.seed), sim::to_string(e.r.outcome)));
        if (&f == &fields7.front() && !k.noise) {
          std::vector<std::pair<std::string, const sim::EpisodeResult*>> rr{{"noise off", &e.r}};
          rep.figures.push_back({"fig7_path", "Pursuit of the moving target (cf. Fig. 7; grey: the target every 0.5 s)",
                                 "", "", path_figure(f, rr, true)});
        }
      }
      parts.push_back(fmt::format("{}: closest {} m", f.name, fmt_list(closest, "{:.2f}")));
    }
    rep.claims.push_back({"fig7.intercept", "4.5, Fig. 7", "the moving target is correctly intercepted", "intercepted",
                          join(parts) + runs_note, "within 1.25 m of the target while it still moves; no collision, not lost",
                          "trails at 1.47-1.49 m from 6.6 s until the target stops", ok});
  }

  // ---------------------------------------------------------------- Figures 8 and 9 (section 5)
  {
    const Field snell = field_from_file(c, "environments/snell_third_floor.yaml");
    struct Route {
      const char* id;
      const char* fig;
      const char* claim;
      const char* goal;
      const char* commands;
    };
    const Route routes[] = {
        {"fig8.route", "5, Fig. 8", "elevators to the Snell-Dana doorway in three approaches (vending machine sign, doorknob, door sign)",
         "snell_dana_doorway", "approach:vending_machine_sign,approach:doorknob,approach:door_sign"},
        {"fig9.route", "5, Fig. 9", "elevators to the office in four approaches (fire alarm, office door sign, fire alarm, poster)",
         "office", "approach:fire_alarm_1,approach:office_door_sign,approach:fire_alarm_2,approach:office_poster"}};
    for (const auto& rt : routes) {
      const auto* goal = snell.world->env().find_goal(rt.goal);
      const auto* start = snell.world->env().find_start("elevators");
      if (!goal || !start) throw std::invalid_argument("snell_third_floor: no elevators start or goal");
      auto robot = c.robot;
      auto cat = c.catalog;
      const sim::Simulator sim(*snell.world, robot, cat);
      std::string err;
      const auto cmds = sim::parse_commands(rt.commands, &err);
      bool ok = true;
      std::vector<std::string> parts;
      for (const auto& k : keys) {
        sim::Options o;
        o.noise = k.noise;
        o.seed = k.seed;
        o.trace = true;
        const auto r = sim.run(sim::start_state(*start), *cmds, o, goal);
        ok = ok && r.outcome == sim::Outcome::reached && r.min_clearance_m > 0;
        parts.push_back(fmt::format("{}: {} in {:.1f} s, {:.1f} m", run_name(k.noise, k.seed), sim::to_string(r.outcome),
                                    r.sim_time_s, r.path_length_m));
        if (!k.noise) {
          std::vector<std::pair<std::string, const sim::EpisodeResult*>> rr{{"noise off", &r}};
          rep.figures.push_back({std::string(rt.id).substr(0, 4) + "_path",
                                 fmt::format("Path of the robot to {} (cf. section {})", rt.goal, rt.fig), "", "",
                                 path_figure(snell, rr, false)});
        }
      }
      rep.claims.push_back({rt.id, rt.fig, rt.claim, "reached", join(parts),
                            "the goal reached with these commands, no collision (noise off and seeds 1-3)", "reached", ok});
    }
  }

  // ---------------------------------------------------------------- stability (4.6)
  if (opt.stability_grid) {
    struct T {
      double c, h, b;
      const char* kind;
    };
    const T grid[] = {{50, 10, 5, "ordered"},     {50, 20, 10, "ordered"},     {40, 20, 5, "ordered"},
                      {50, 40, 20, "ordered"},    {30, 20, 10, "ordered"},     {20, 10, 5, "ordered"},
                      {50, 20, 5, "ordered"},     {40, 10, 5, "ordered"},      {10, 10, 10, "equal"},
                      {20, 20, 20, "equal"},      {50, 50, 50, "equal"},       {5, 5, 5, "equal"},
                      {10, 50, 5, "breaks order"}, {5, 10, 50, "breaks order"}, {10, 5, 50, "breaks order"},
                      {5, 50, 10, "breaks order"}, {20, 50, 10, "breaks order"}, {50, 5, 10, "breaks order"}};
    const auto& f = fields6.front();
    int ordered_max = 0;
    for (const auto& t : grid) {
      const Overrides ov{{"robot.joints.camera_left.rate", t.c}, {"robot.joints.camera_right.rate", t.c},
                         {"robot.joints.head_pan.rate", t.h}, {"robot.joints.base.rate", t.b}};
      const auto e = run(c, f, "approach:target", ov, false, 1);
      // Counted over the approach, up to the first frame within 0.1 m of the
      // stop distance: after it an oscillating head never gives the
      // converged range a stop needs, and swings on in place (outcome stuck).
      std::vector<double> hp, hd;
      for (const auto& row : e.r.trace) {
        hp.push_back(rad2deg(row.head_pan)), hd.push_back(rad2deg(row.heading));
        if (std::hypot(row.x - row.target_x, row.y - row.target_y) <= e.stop_distance + 0.1) break;
      }
      GridRow g{t.c, t.h, t.b, t.kind, f.name, std::string(sim::to_string(e.r.outcome)), reversals(hp, kBand),
                reversals(hd, kBand), total_variation(hp), total_variation(hd), e.r.sim_time_s, e.r.path_length_m};
      if (g.kind == std::string("ordered")) ordered_max = std::max(ordered_max, g.head_reversals + g.heading_reversals);
      rep.grid.push_back(g);
    }
    // Against the paper's own triple (50/10/5), whose total variation (head +
    // heading) is the turn the task needs. Smooth (ordered): at most 10
    // reversals (head + heading) and a total variation within 15% of it.
    // Oscillating: twice the worst ordered reversals, or 30% more variation.
    double tv_paper = 0;
    int rev_max = 0;
    for (const auto& g : rep.grid) {
      if (g.cameras == 50 && g.head == 10 && g.base == 5) tv_paper = g.head_tv_deg + g.heading_tv_deg;
      if (g.kind == std::string("ordered")) rev_max = std::max(rev_max, g.head_reversals + g.heading_reversals);
    }
    (void)ordered_max;
    const int smooth_rev = 10;
    const double smooth_tv = 1.15 * tv_paper, osc_tv = 1.3 * tv_paper;
    const int osc_rev = 2 * rev_max;
    std::vector<std::string> ord, eq, brk;
    bool ord_ok = true, eq_ok = true;
    int brk_n = 0, brk_osc = 0;
    for (const auto& g : rep.grid) {
      const int n = g.head_reversals + g.heading_reversals;
      const double tv = g.head_tv_deg + g.heading_tv_deg;
      const auto s = fmt::format("{:g}/{:g}/{:g}: {} rev, TV {:.0f}", g.cameras, g.head, g.base, n, tv);
      const bool osc = n >= osc_rev || tv >= osc_tv;
      if (g.kind == std::string("ordered")) ord.push_back(s), ord_ok = ord_ok && n <= smooth_rev && tv <= smooth_tv;
      else if (g.kind == std::string("equal")) eq.push_back(s), eq_ok = eq_ok && osc;
      else brk.push_back(s), ++brk_n, brk_osc += osc;
    }
    rep.claims.push_back({"stability.ordered", "4.6", "smooth only if cameras faster than head faster than base",
                          "smooth", "reversals (head + heading) and TV (deg): " + join(ord),
                          fmt::format("every ordered triple: at most {} reversals, TV at most {:.0f} (1.15 x that of 50/10/5)", smooth_rev, smooth_tv),
                          "50/20/10: 15 head reversals", ord_ok});
    const std::string osc_rule = fmt::format("at least {} reversals (2 x the worst ordered) or TV at least {:.0f} (1.3 x that of 50/10/5)", osc_rev, osc_tv);
    rep.claims.push_back({"stability.equal", "4.6", "all joints oscillate when the response times are the same",
                          "oscillate", join(eq), "every equal triple: " + osc_rule,
                          "10/10/10: 13 head reversals, only 1.4 deg", eq_ok});
    rep.claims.push_back({"stability.breaks_order", "4.6", "not smooth when the order is broken", "oscillate",
                          fmt::format("{} ({} of {} oscillate)", join(brk), brk_osc, brk_n),
                          "every triple that breaks the order: " + osc_rule,
                          "10/50/5 smooth (1 reversal)", brk_osc == brk_n});
    // Chart: reversals per triple.
    std::string svg;
    {
      const double W = 700, H = 320, L = 50, B = 90, T = 30;
      const double bw = (W - L - 20) / rep.grid.size();
      int ymax = 1;
      for (const auto& g : rep.grid) ymax = std::max(ymax, g.head_reversals + g.heading_reversals);
      svg = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                        "font-size=\"11\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
                        "<text x=\"{}\" y=\"18\" font-size=\"13\">Reversals (head pan + heading) per rate triple "
                        "cameras/head/base, Figure 6 run, noise off</text>\n",
                        W, H, L);
      for (size_t i = 0; i < rep.grid.size(); ++i) {
        const auto& g = rep.grid[i];
        const int n = g.head_reversals + g.heading_reversals;
        const double h = (H - T - B) * n / ymax, x = L + i * bw;
        const char* col = g.kind == std::string("ordered") ? "#2ca02c" : g.kind == std::string("equal") ? "#d62728" : "#ff7f0e";
        svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>"
                           "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>"
                           "<text transform=\"translate({:.1f} {}) rotate(-60)\" text-anchor=\"end\">{:g}/{:g}/{:g}</text>\n",
                           x + 2, H - B - h, bw - 4, h, col, x + bw / 2, H - B - h - 3, n, x + bw / 2, H - B + 12,
                           g.cameras, g.head, g.base);
      }
      svg += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\" stroke=\"#888\"/>"
                         "<text x=\"{}\" y=\"{}\" fill=\"#2ca02c\">ordered</text><text x=\"{}\" y=\"{}\" fill=\"#d62728\">equal</text>"
                         "<text x=\"{}\" y=\"{}\" fill=\"#ff7f0e\">breaks the order</text></svg>\n",
                         L, W - 20, H - B, H - B, W - 230, T + 10, W - 160, T + 10, W - 110, T + 10);
    }
    rep.figures.push_back({"stability_grid", "Stability grid (section 4.6)", "", "", svg});
    // Figure: heading over time for three triples.
    std::vector<Series> ss;
    for (const auto& t : {T{50, 10, 5, ""}, T{20, 20, 20, ""}, T{10, 50, 5, ""}}) {
      const Overrides ov{{"robot.joints.camera_left.rate", t.c}, {"robot.joints.camera_right.rate", t.c},
                         {"robot.joints.head_pan.rate", t.h}, {"robot.joints.base.rate", t.b}};
      const auto e = run(c, f, "approach:target", ov, false, 1);
      ss.push_back(trace_series(fmt::format("{:g}/{:g}/{:g}", t.c, t.h, t.b), e.r, &sim::TraceRow::head_pan));
    }
    rep.figures.push_back({"stability_head", "Head pan for three rate triples", "", "",
                           line_chart("Head pan: ordered 50/10/5 vs equal 20/20/20 vs 10/50/5", "time (s)", "head pan (deg)", ss)});
  }

  // ---------------------------------------------------------------- readings and additions
  if (opt.variants) {
    const Field moving = field_from_file(c, "environments/crisman1993_moving_target.yaml");
    // The bundled Figure 6 field's crates, occluding; and the field as it was before (0.17 m, occluding).
    const Field occluding = field_from_text(
        "open_field_occluding", figure6_field_yaml("open_field_occluding", {{4.5, 0.6, 1}, {8.0, 1.05, -1}}, true));
    const Field old_field = field_from_text("open_field_before", R"(name: open_field_before
boundary: [[-8, -10], [22, -10], [22, 14], [-8, 14]]
obstacles:
  - {id: obstacle_1, polygon: [[3.3, 0.9], [4.7, 0.9], [4.7, 2.1], [3.3, 2.1]]}
  - {id: obstacle_2, polygon: [[6.2, 5.53], [7.6, 5.53], [7.6, 6.9], [6.2, 6.9]]}
landmarks: [{id: target, at: [10, 7]}]
starts: [{id: origin, at: [0, 0], heading: 0}]
goals: []
)");
    struct V {
      std::string name, what;
      Overrides ov;
      bool damped = false;
      const Field* field6 = nullptr;
    };
    const Overrides earlier{{"robot.tracker.servo_coupling", 0},      {"robot.tracker.range_frames", 1},
                            {"robot.tracker.converged_deg", 90},      {"robot.max_accel", 2},
                            {"robot.mediator.target_gain", 2},        {"robot.mediator.lookahead_s", 1},
                            {"robot.mediator.side_distance_m", 0.45}, {"robot.mediator.corridor", 0},
                            {"robot.mediator.vergence_fraction", 0},  {"robot.mediator.turn_slowdown_goal", 0}};
    const std::vector<V> vs = {
        {"the bundled profile", "as published", {}},
        {"joint_model first_order -> critically_damped", "paper: \"second-order, critically damped\" (its formula is first order)", {}, true},
        {"rates read as time constants tau: 1/50, 1/10, 1/5", "paper: exp(-t/tau) with tau = 50, 10, 5",
         {{"robot.joints.camera_left.rate", 0.02}, {"robot.joints.camera_right.rate", 0.02},
          {"robot.joints.head_pan.rate", 0.1}, {"robot.joints.base.rate", 0.2}}},
        {"tracker.servo_coupling 1 -> 0", "ours: servos at the sub-step rate (0: desired angles held per period)",
         {{"robot.tracker.servo_coupling", 0}}},
        {"tracker.range_frames 3 -> 1, converged_deg 1 -> 90", "ours: stop only on a confirmed range (issue 13)",
         {{"robot.tracker.range_frames", 1}, {"robot.tracker.converged_deg", 90}}},
        {"max_accel 6 -> 2 m/s^2", "ours: the paper limits acceleration, value not given", {{"robot.max_accel", 2}}},
        {"mediator.target_gain 6 -> 2 1/s", "ours: slows into the stop distance", {{"robot.mediator.target_gain", 2}}},
        {"mediator.brake_fraction 0.75 -> 0.25", "ours: braking law v <= sqrt(2 f a s)", {{"robot.mediator.brake_fraction", 0.25}}},
        {"mediator.turn_slowdown 1 -> 0", "ours: speed x cos(steering angle)", {{"robot.mediator.turn_slowdown", 0}}},
        {"mediator.turn_slowdown_goal 1 -> 0", "ours: slow down by the goal's bearing too", {{"robot.mediator.turn_slowdown_goal", 0}}},
        {"mediator.corridor 1 -> 0", "ours: only echoes that can lie in the corridor block", {{"robot.mediator.corridor", 0}}},
        {"mediator.lookahead_s 0.5 -> 1", "ours: blocking distance grows with speed", {{"robot.mediator.lookahead_s", 1}}},
        {"mediator.side_distance_m 0.3 -> 0.45", "ours: room for the body", {{"robot.mediator.side_distance_m", 0.45}}},
        {"mediator.vergence_fraction 0.3 -> 0", "ours: close no faster than the cameras verge",
         {{"robot.mediator.vergence_fraction", 0}}},
        {"tracking_range 15 -> 12 m", "ours: the target starts 12.2 m away", {{"robot.tracking_range", 12}}},
        {"crates occlude (occludes: true)", "ours: obstacles block sight unless low", {}, false, &occluding},
        {"the model before issue 14", "every value this issue changed set back, on the bundled field", earlier},
        {"the model and the field before", "before issue 14: obstacles 0.17 m from the line, occluding", earlier, false,
         &old_field},
    };
    const double d60 = c.robot.stereo_baseline / 2 / std::tan(deg2rad(60));
    for (const auto& v : vs) {
      Variant out;
      out.name = v.name;
      out.what = v.what;
      const auto e6 = run(c, v.field6 ? *v.field6 : fields6.front(), "approach:target", v.ov, false, 1, false, v.damped);
      const auto m6 = measure6(e6);
      out.outcome6 = m6.outcome;
      out.time6 = m6.time;
      out.mean_sum6 = m6.mean_sum;
      out.head_late6 = m6.head_late;
      Overrides to_target = v.ov;
      to_target.emplace_back("primitives.approach.stop_distance_m", 0.05);
      const auto e4 = run(c, fields6.front(), "approach:target", to_target, false, 1, false, v.damped);
      for (const auto& row : e4.r.trace)
        if (std::hypot(row.x - row.target_x, row.y - row.target_y) <= d60) {
          out.verged = 0.5 * (std::abs(rad2deg(row.cam_left)) + std::abs(rad2deg(row.cam_right)));
          break;
        }
      const auto e7 = run(c, moving, "approach:target", v.ov, false, 1, false, v.damped);
      const auto* target = moving.world->env().find_landmark("target");
      out.closest7 = 1e9;
      for (const auto& row : e7.r.trace) {
        if ((world::landmark_position(*target, row.t) - world::landmark_position(*target, row.t + 0.1)).norm() < 1e-6) continue;
        out.closest7 = std::min(out.closest7, std::hypot(row.x - row.target_x, row.y - row.target_y));
      }
      out.outcome7 = std::string(sim::to_string(e7.r.outcome));
      rep.variants.push_back(std::move(out));
    }
  }
  return rep;
}

std::string markdown(const Report& r) {
  std::string s =
      "# The paper, reproduced\n\n"
      "Generated by `deixis reproduce` (src/paper/reproduce.cpp) from the bundled profile\n"
      "`catalog/robots/crisman1993.yaml`; do not edit by hand. Every row is a claim of Crisman (1993),\n"
      "sections 4.4-4.6, measured on the bundled fields (and, in the tests, on fields generated there);\n"
      "tests/paper/reproduce_test.cpp fails when a verdict changes. The model's readings of the paper\n"
      "and their effects: docs/robot-model.md; the stability study: docs/stability.md.\n\n";
  int held = 0;
  for (const auto& c : r.claims) held += c.holds;
  s += fmt::format("**{} of {} claims reproduced.**\n\n", held, r.claims.size());
  s += "| claim | section | paper | measured | tolerance | verdict | before (issue 14) |\n|---|---|---|---|---|---|---|\n";
  auto esc = [](std::string t) {
    std::string o;
    for (char ch : t) o += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return o;
  };
  for (const auto& c : r.claims)
    s += fmt::format("| `{}`: {} | {} | {} | {} | {} | **{}** | {} |\n", c.id, esc(c.claim), c.section, esc(c.paper),
                     esc(c.measured), esc(c.tolerance), c.holds ? "reproduced" : "NOT reproduced", esc(c.before));
  if (!r.grid.empty()) {
    s += "\n## Stability grid (section 4.6)\n\nFigure 6 run, noise off; reversals counted with a 0.5 deg band.\n\n"
         "| cameras, head, base (1/s) | kind | outcome | head-pan reversals | head-pan TV (deg) | heading reversals | "
         "heading TV (deg) | time (s) | path (m) |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : r.grid)
      s += fmt::format("| {:g}, {:g}, {:g} | {} | {} | {} | {:.1f} | {} | {:.1f} | {:.1f} | {:.2f} |\n", g.cameras, g.head,
                       g.base, g.kind, g.outcome, g.head_reversals, g.head_tv_deg, g.heading_reversals, g.heading_tv_deg,
                       g.time_s, g.path_m);
  }
  if (!r.variants.empty()) {
    s += "\n## Readings and additions, one at a time\n\n"
         "Each row sets one reading of the paper or one of the project's additions the other way (noise off).\n"
         "Figure 6: the bundled field; verged: the pans' mean magnitude when the run to the target (stop\n"
         "distance 0.05 m) first comes within 0.087 m (the paper: 60 deg); Figure 7: the closest approach\n"
         "to the target while it moves.\n\n"
         "| setting | what | Fig. 6 outcome | Fig. 6 time (s) | mean \\|L + R\\| (deg) | head after 1.5 s, max (deg) | "
         "verged (deg) | Fig. 7 closest (m) | Fig. 7 outcome |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& v : r.variants)
      s += fmt::format("| {} | {} | {} | {:.1f} | {} | {:.1f} | {} | {:.2f} | {} |\n", esc(v.name), esc(v.what), v.outcome6,
                       v.time6, v.mean_sum6 > 1e8 ? std::string("-") : fmt::format("{:.2f}", v.mean_sum6), v.head_late6,
                       v.verged > 0 ? fmt::format("{:.1f}", v.verged) : std::string("never"), v.closest7, v.outcome7);
  }
  s += "\n## Figures\n\n";
  for (const auto& f : r.figures) s += fmt::format("![{}](figures/{}.svg)\n\n", f.title, f.id);
  for (const auto& n : r.notes) s += n + "\n\n";
  return s;
}

std::string html(const Report& r) {
  std::string s =
      "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>deixis: the paper, reproduced</title>"
      "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:3px 6px;font-size:13px;vertical-align:top}.ok{color:#1a7f37}.no{color:#b00}"
      "</style></head><body><h1>The paper, reproduced</h1><p>Generated by <code>deixis reproduce</code>; "
      "Crisman (1993), sections 4.4-4.6.</p><table><tr><th>claim</th><th>section</th><th>paper</th><th>measured</th>"
      "<th>tolerance</th><th>verdict</th><th>before</th></tr>";
  for (const auto& c : r.claims)
    s += fmt::format("<tr><td><code>{}</code> {}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td></tr>",
                     render::xml_escape(c.id), render::xml_escape(c.claim), render::xml_escape(c.section),
                     render::xml_escape(c.paper), render::xml_escape(c.measured), render::xml_escape(c.tolerance),
                     c.holds ? "ok" : "no", c.holds ? "reproduced" : "NOT reproduced", render::xml_escape(c.before));
  s += "</table>";
  for (const auto& f : r.figures) {
    std::string svg = f.svg;
    if (svg.rfind("<?xml", 0) == 0) svg = svg.substr(svg.find("?>") + 2);
    s += fmt::format("<h2>{}</h2>{}", render::xml_escape(f.title), svg);
  }
  return s + "</body></html>\n";
}

}  // namespace deixis::paper
