#pragma once
// SVG drawings of an environment (walls, obstacles, landmarks, starts, goals)
// with optional paths on top. Every name and label is XML-escaped.
#include <string>
#include <string_view>
#include <vector>

#include "deixis/world/environment.hpp"

namespace deixis::render {

struct SvgPath {
  std::vector<world::Vec2> points;  // m, world frame
  std::string color = "#d62728";
  double width_px = 2.0;
  std::string css_class = "path";
  std::vector<world::Vec2> markers;  // e.g. where each command began
  std::vector<std::string> marker_titles;
  std::vector<world::Vec2> poses_xy;  // robot outlines drawn at intervals
  std::vector<double> poses_heading;  // rad
  double robot_radius = 0.0;          // m, 0 = no outlines
};

struct SvgMapOptions {
  double width_px = 900;  // the drawing is scaled to this width
  bool labels = true;     // landmark / start / goal labels as text
  bool standalone = true; // include the XML prolog
  bool fit_labels = false; // landmark labels in the right part of the map end at the mark (stay inside the drawing)
};

std::string xml_escape(std::string_view s);
std::string svg_map(const world::Environment& env, const SvgMapOptions& opt = {},
                    const std::vector<SvgPath>& paths = {});
// Only the <g> elements of `paths`, in the frame svg_map(env, opt) uses, to add
// to a map later (the HTML report inserts them hidden and shows them on demand).
std::string svg_paths(const world::Environment& env, const SvgMapOptions& opt, const std::vector<SvgPath>& paths);

}  // namespace deixis::render
