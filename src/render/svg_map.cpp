#include "deixis/render/svg_map.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "deixis/geometry/polygon.hpp"

namespace deixis::render {

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {
struct Frame {
  double xmin, ymax, s, pad;
  double X(double x) const { return (x - xmin) * s + pad; }
  double Y(double y) const { return (ymax - y) * s + pad; }
};

std::string points_attr(const Frame& f, const std::vector<world::Vec2>& pts) {
  std::string out;
  for (const auto& p : pts) out += fmt::format("{:.2f},{:.2f} ", f.X(p.x()), f.Y(p.y()));
  if (!out.empty()) out.pop_back();
  return out;
}

std::string paths_svg(const Frame& f, double s, const std::vector<SvgPath>& paths) {
  std::string o;
  for (const auto& p : paths) {
    o += fmt::format("<g class=\"{}\">", xml_escape(p.css_class));
    if (p.robot_radius > 0)
      for (size_t i = 0; i < p.poses_xy.size(); ++i) {
        const double x = f.X(p.poses_xy[i].x()), y = f.Y(p.poses_xy[i].y()), r = p.robot_radius * s;
        const double th = i < p.poses_heading.size() ? p.poses_heading[i] : 0;
        o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"none\" stroke=\"{}\" stroke-opacity=\"0.45\"/>"
                         "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-opacity=\"0.6\"/>",
                         x, y, r, p.color, x, y, x + r * std::cos(th), y - r * std::sin(th), p.color);
      }
    o += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.1f}\" "
                     "stroke-linejoin=\"round\"/>",
                     points_attr(f, p.points), p.color, p.width_px);
    for (size_t i = 0; i < p.markers.size(); ++i) {
      o += fmt::format("<circle class=\"command-start\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"#fff\" stroke=\"{}\" "
                       "stroke-width=\"2\">",
                       f.X(p.markers[i].x()), f.Y(p.markers[i].y()), p.color);
      if (i < p.marker_titles.size()) o += fmt::format("<title>{}</title>", xml_escape(p.marker_titles[i]));
      o += "</circle>";
    }
    o += "</g>\n";
  }
  return o;
}

Frame frame_of(const world::Environment& env, const SvgMapOptions& opt) {
  const geo::Box b = geo::bounding_box(env.boundary);
  const double pad = 24;
  const double s = (opt.width_px - 2 * pad) / std::max(b.width(), 1e-3);
  return Frame{b.xmin, b.ymax, s, pad};
}
}  // namespace

std::string svg_map(const world::Environment& env, const SvgMapOptions& opt, const std::vector<SvgPath>& paths) {
  const geo::Box b = geo::bounding_box(env.boundary);
  const double pad = 24;
  const double s = (opt.width_px - 2 * pad) / std::max(b.width(), 1e-3);
  const Frame f{b.xmin, b.ymax, s, pad};
  const double W = opt.width_px, H = b.height() * s + 2 * pad;
  const double font = std::clamp(s * 0.25, 8.0, 13.0);
  std::string o;
  if (opt.standalone) o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"deixis-map\" viewBox=\"0 0 {:.0f} {:.0f}\" width=\"{:.0f}\" "
      "height=\"{:.0f}\" font-family=\"sans-serif\" font-size=\"{:.1f}\">\n",
      W, H, W, H, font);
  o += fmt::format("<title>{}</title>\n", xml_escape(env.name));
  o += fmt::format("<polygon class=\"boundary\" points=\"{}\" fill=\"#fbfaf7\" stroke=\"#222\" stroke-width=\"2\"/>\n",
                   points_attr(f, env.boundary));
  for (const auto& ob : env.obstacles)
    o += fmt::format("<polygon class=\"obstacle\" points=\"{}\" fill=\"#9a9a9a\" stroke=\"#444\" stroke-width=\"1\">"
                     "<title>{}</title></polygon>\n",
                     points_attr(f, ob.polygon), xml_escape(ob.id));
  // Scale bar: 1, 5 or 10 m, whichever fits about a fifth of the width.
  double bar = 1;
  for (double c : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    if (c * s <= W / 5) bar = c;
  o += fmt::format("<g class=\"scale\"><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#000\" "
                   "stroke-width=\"2\"/><text x=\"{0:.1f}\" y=\"{3:.1f}\">{4} m</text></g>\n",
                   pad, H - 6, pad + bar * s, H - 10, bar);
  for (const auto& g : env.goals) {
    o += fmt::format("<g class=\"goal\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#2ca02c\" fill-opacity=\"0.18\" "
                     "stroke=\"#2ca02c\" stroke-dasharray=\"4 2\"/><title>goal {}</title>",
                     f.X(g.at.x()), f.Y(g.at.y()), g.radius * s, xml_escape(g.id));
    if (opt.labels)
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"#1a6e1a\" text-anchor=\"middle\">{}</text>", f.X(g.at.x()),
                       f.Y(g.at.y()) + font * 0.35, xml_escape(g.id));
    o += "</g>\n";
  }
  for (const auto& st : env.starts) {
    const double x = f.X(st.at.x()), y = f.Y(st.at.y()), r = std::max(5.0, 0.25 * s);
    const double hx = x + 1.8 * r * std::cos(st.heading), hy = y - 1.8 * r * std::sin(st.heading);
    o += fmt::format("<g class=\"start\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#1f77b4\"/>"
                     "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#1f77b4\" stroke-width=\"2\"/>"
                     "<title>start {}</title>",
                     x, y, r, x, y, hx, hy, xml_escape(st.id));
    if (opt.labels)
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"#1f77b4\">{}</text>", x + r + 2, y + r + font,
                       xml_escape(st.id));
    o += "</g>\n";
  }
  for (const auto& l : env.landmarks) {
    const double x = f.X(l.at.x()), y = f.Y(l.at.y()), r = 5;
    o += fmt::format("<g class=\"landmark\"><polygon points=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\" "
                     "fill=\"#ff7f0e\" stroke=\"#7a3d00\"/>",
                     x, y - r, x + r, y, x, y + r, x - r, y);
    if (l.facing)
      o += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#7a3d00\"/>", x, y,
                       x + 12 * std::cos(*l.facing), y - 12 * std::sin(*l.facing));
    if (l.motion.kind != world::LandmarkMotion::Kind::none) {
      std::vector<world::Vec2> track;
      const double T = l.motion.kind == world::LandmarkMotion::Kind::spiral ? l.motion.duration : 60.0;
      for (int k = 0; k <= 60; ++k) track.push_back(world::landmark_position(l, T * k / 60.0));
      o += fmt::format("<polyline class=\"landmark-motion\" points=\"{}\" fill=\"none\" stroke=\"#ff7f0e\" "
                       "stroke-dasharray=\"3 3\"/>",
                       points_attr(f, track));
    }
    o += fmt::format("<title>{} ({})</title>", xml_escape(l.label), xml_escape(l.id));
    if (opt.labels && opt.fit_labels && x > 0.55 * W)
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"#7a3d00\" text-anchor=\"end\">{}</text>", x - r - 2,
                       y - r, xml_escape(l.label));
    else if (opt.labels)
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"#7a3d00\">{}</text>", x + r + 2, y - r,
                       xml_escape(l.label));
    o += "</g>\n";
  }
  o += paths_svg(f, s, paths);
  o += "</svg>\n";
  return o;
}

std::string svg_paths(const world::Environment& env, const SvgMapOptions& opt, const std::vector<SvgPath>& paths) {
  const Frame f = frame_of(env, opt);
  return paths_svg(f, f.s, paths);
}

}  // namespace deixis::render
