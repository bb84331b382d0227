#pragma once
// SVG drawings of an environment (walls, obstacles, landmarks, starts, goals)
// with optional paths on top. Every name and label is XML-escaped.
#include <optional>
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
  // Where a failed run ended (a vermillion cross, used for nothing else), its outcome beside it.
  std::optional<world::Vec2> failure;
  std::string failure_title, failure_label;
};

struct SvgMapOptions {
  double width_px = 900;  // the drawing is scaled to this width
  bool labels = true;     // landmark / start / goal labels as text
  bool standalone = true; // include the XML prolog
  bool fit_labels = false; // kept for callers; every label is placed inside the drawing now
};

// Where the labels of starts, goals and landmarks go: beside their mark,
// inside the drawing and clear of every other label and mark, moved out
// along a leader line when there is no room nearby. Starts and goals are
// placed first. A label with no room anywhere is left off the map (its mark
// keeps the name as a hover title); `unplaced` lists those.
struct LabelBox {
  double x0, y0, x1, y1;  // px, the drawing's frame (y down)
};
struct PlacedLabel {
  std::string kind;  // start | goal | landmark
  std::string id, text;
  double anchor_x, anchor_y;  // px, the mark
  LabelBox box;
  bool leader = false;  // drawn with a line to its mark
};
struct LabelLayout {
  double width = 0, height = 0;  // the drawing's size, px
  double font_px = 0;
  std::vector<PlacedLabel> placed;
  std::vector<PlacedLabel> unplaced;  // box undefined
};
LabelLayout label_layout(const world::Environment& env, const SvgMapOptions& opt = {});

std::string xml_escape(std::string_view s);
std::string svg_map(const world::Environment& env, const SvgMapOptions& opt = {},
                    const std::vector<SvgPath>& paths = {});
// Only the <g> elements of `paths`, in the frame svg_map(env, opt) uses, to add
// to a map later (the HTML report inserts them hidden and shows them on demand).
std::string svg_paths(const world::Environment& env, const SvgMapOptions& opt, const std::vector<SvgPath>& paths);

// Where the world point `p` (m) lands in svg_map(env, opt)'s pixels.
world::Vec2 svg_point(const world::Environment& env, const SvgMapOptions& opt, world::Vec2 p);

}  // namespace deixis::render
