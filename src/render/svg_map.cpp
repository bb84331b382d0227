#include "deixis/render/svg_map.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string_view>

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
    if (p.failure) {
      const double x = f.X(p.failure->x()), y = f.Y(p.failure->y()), r = 7;
      o += fmt::format("<g class=\"failure-point\"><path d=\"M{0:.1f},{1:.1f}L{2:.1f},{3:.1f}M{0:.1f},{3:.1f}L{2:.1f},{1:.1f}\" "
                       "stroke=\"#fff\" stroke-width=\"6\"/><path d=\"M{0:.1f},{1:.1f}L{2:.1f},{3:.1f}M{0:.1f},{3:.1f}"
                       "L{2:.1f},{1:.1f}\" stroke=\"#d55e00\" stroke-width=\"3\"/>",
                       x - r, y - r, x + r, y + r);
      if (!p.failure_label.empty())
        o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#a33f00\" font-weight=\"bold\" stroke=\"#fff\" "
                         "stroke-width=\"3\" paint-order=\"stroke\">{}</text>",
                         x + r + 3, y - r, xml_escape(p.failure_label));
      o += fmt::format("<title>{}</title></g>", xml_escape(p.failure_title));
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

// Width of `text` at font size `f` in DejaVu Sans (the fallback sans-serif),
// estimated per character on the generous side, so a label never runs into
// its neighbour when drawn.
double text_width(std::string_view text, double f) {
  double w = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      if ((c & 0xC0) != 0x80) w += 0.72;  // one per UTF-8 lead byte
    } else if (c == ' ') {
      w += 0.34;
    } else if (std::strchr("iljtfr.,:;'!|()[]", c)) {
      w += 0.42;
    } else if (std::isupper(c) || std::strchr("mwMW@%&", c)) {
      w += 0.80;
    } else {
      w += 0.64;
    }
  }
  return w * f + 4;
}

bool overlaps(const LabelBox& a, const LabelBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

}  // namespace

LabelLayout label_layout(const world::Environment& env, const SvgMapOptions& opt) {
  const geo::Box b = geo::bounding_box(env.boundary);
  const double pad = 24;
  const double s = (opt.width_px - 2 * pad) / std::max(b.width(), 1e-3);
  const Frame f{b.xmin, b.ymax, s, pad};
  LabelLayout out;
  out.width = opt.width_px;
  out.height = b.height() * s + 2 * pad;
  const double font = std::clamp(s * 0.25, 8.0, 13.0);
  out.font_px = font;
  struct Want {
    std::string kind, id, text;
    double x, y, r;  // the mark's centre and radius, px
  };
  std::vector<Want> wants;
  for (const auto& st : env.starts) wants.push_back({"start", st.id, st.id, f.X(st.at.x()), f.Y(st.at.y()), std::max(5.0, 0.25 * s)});
  for (const auto& g : env.goals) wants.push_back({"goal", g.id, g.id, f.X(g.at.x()), f.Y(g.at.y()), 4});
  for (const auto& l : env.landmarks)
    wants.push_back({"landmark", l.id, l.label.empty() ? l.id : l.label, f.X(l.at.x()), f.Y(l.at.y()), 5});
  // Marks and the scale bar are in the way of every label but their own.
  std::vector<LabelBox> taken;
  for (const auto& w : wants) taken.push_back({w.x - w.r, w.y - w.r, w.x + w.r, w.y + w.r});
  taken.push_back({pad - 2, out.height - 24, pad + 160, out.height});
  const double h = font * 1.2;
  static const double dirs[][2] = {{1, 0}, {-1, 0}, {0, -1}, {0, 1}, {1, -1}, {-1, -1}, {1, 1}, {-1, 1}};
  for (std::size_t i = 0; i < wants.size(); ++i) {
    const auto& w = wants[i];
    const double tw = text_width(w.text, font);
    PlacedLabel p{w.kind, w.id, w.text, w.x, w.y, {}, false};
    bool done = false;
    for (double d : {2.0, 6.0, 14.0, 26.0, 42.0, 62.0, 90.0, 130.0}) {
      for (const auto& u : dirs) {
        const double ux = u[0], uy = u[1];
        const double px = w.x + ux * (w.r + d), py = w.y + uy * (w.r + d);
        LabelBox box;
        box.x0 = ux > 0 ? px : ux < 0 ? px - tw : px - tw / 2;
        box.y0 = uy > 0 ? py : uy < 0 ? py - h : py - h / 2;
        box.x1 = box.x0 + tw;
        box.y1 = box.y0 + h;
        if (box.x0 < 1 || box.y0 < 1 || box.x1 > out.width - 1 || box.y1 > out.height - 1) continue;
        bool clear = true;
        for (std::size_t k = 0; k < taken.size() && clear; ++k)
          if (k != i && overlaps(box, taken[k])) clear = false;
        if (!clear) continue;
        p.box = box;
        p.leader = d > 6.0;
        done = true;
        break;
      }
      if (done) break;
    }
    if (done) {
      taken.push_back(p.box);
      out.placed.push_back(p);
    } else {
      out.unplaced.push_back(p);
    }
  }
  return out;
}

namespace {

std::string labels_svg(const LabelLayout& lay) {
  std::string o = "<g class=\"labels\">";
  for (const auto& p : lay.placed) {
    const char* fill = p.kind == "start" ? "#1a1a1a" : p.kind == "goal" ? "#1a5c1a" : "#6b3600";
    if (p.leader) {
      // From the mark to the nearest point of the label's box.
      const double cx = std::clamp(p.anchor_x, p.box.x0, p.box.x1), cy = std::clamp(p.anchor_y, p.box.y0, p.box.y1);
      o += fmt::format("<line class=\"leader\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
                       "stroke-width=\"0.8\" stroke-opacity=\"0.7\"/>",
                       p.anchor_x, p.anchor_y, cx, cy, fill);
    }
    o += fmt::format("<text class=\"label label-{}\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\" data-id=\"{}\">{}</text>",
                     p.kind, p.box.x0 + 2, p.box.y1 - 0.28 * (p.box.y1 - p.box.y0), fill, xml_escape(p.id),
                     xml_escape(p.text));
  }
  return o + "</g>\n";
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
  // One meaning per colour: the marks are dark and told apart by shape
  // (start: disc with a heading line, goal: dashed ring, landmark: diamond),
  // so the colours stay free for the primitive sets' paths.
  for (const auto& g : env.goals)
    o += fmt::format("<g class=\"goal\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#1a5c1a\" fill-opacity=\"0.10\" "
                     "stroke=\"#1a5c1a\" stroke-dasharray=\"4 2\"/><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2\" fill=\"#1a5c1a\"/>"
                     "<title>goal {}</title></g>\n",
                     f.X(g.at.x()), f.Y(g.at.y()), g.radius * s, f.X(g.at.x()), f.Y(g.at.y()), xml_escape(g.id));
  for (const auto& st : env.starts) {
    const double x = f.X(st.at.x()), y = f.Y(st.at.y()), r = std::max(5.0, 0.25 * s);
    const double hx = x + 1.8 * r * std::cos(st.heading), hy = y - 1.8 * r * std::sin(st.heading);
    o += fmt::format("<g class=\"start\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#1a1a1a\"/>"
                     "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#1a1a1a\" stroke-width=\"2\"/>"
                     "<title>start {}</title></g>\n",
                     x, y, r, x, y, hx, hy, xml_escape(st.id));
  }
  for (const auto& l : env.landmarks) {
    const double x = f.X(l.at.x()), y = f.Y(l.at.y()), r = 5;
    o += fmt::format("<g class=\"landmark\"><polygon points=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\" "
                     "fill=\"#b5651d\" stroke=\"#6b3600\"/>",
                     x, y - r, x + r, y, x, y + r, x - r, y);
    if (l.facing)
      o += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#6b3600\"/>", x, y,
                       x + 12 * std::cos(*l.facing), y - 12 * std::sin(*l.facing));
    if (l.motion.kind != world::LandmarkMotion::Kind::none) {
      std::vector<world::Vec2> track;
      const double T = l.motion.kind == world::LandmarkMotion::Kind::spiral ? l.motion.duration : 60.0;
      for (int k = 0; k <= 60; ++k) track.push_back(world::landmark_position(l, T * k / 60.0));
      o += fmt::format("<polyline class=\"landmark-motion\" points=\"{}\" fill=\"none\" stroke=\"#b5651d\" "
                       "stroke-dasharray=\"3 3\"/>",
                       points_attr(f, track));
    }
    o += fmt::format("<title>{} ({})</title></g>\n", xml_escape(l.label), xml_escape(l.id));
  }
  if (opt.labels) o += labels_svg(label_layout(env, opt));
  o += paths_svg(f, s, paths);
  o += "</svg>\n";
  return o;
}

std::string svg_paths(const world::Environment& env, const SvgMapOptions& opt, const std::vector<SvgPath>& paths) {
  const Frame f = frame_of(env, opt);
  return paths_svg(f, f.s, paths);
}

world::Vec2 svg_point(const world::Environment& env, const SvgMapOptions& opt, world::Vec2 p) {
  const Frame f = frame_of(env, opt);
  return {f.X(p.x()), f.Y(p.y())};
}

}  // namespace deixis::render
