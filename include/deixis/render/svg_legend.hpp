#pragma once
// A legend band under a map drawn by svg_map (what each mark means, and the
// episode's outcome), and a mark where an execution failed.
#include <optional>
#include <string>
#include <vector>

#include "deixis/render/svg_map.hpp"

namespace deixis::render {

struct Legend {
  std::string path_color = "#d62728";  // the drawn path's colour
  std::string outcome;                 // e.g. "failure: collision (collided at (3.10, 2.00) during approach:tv)"
  bool success = false;
  std::optional<world::Vec2> failure;  // m, where the execution failed (drawn as a cross)
  std::string failure_title;           // the cross's tooltip
};

// `svg` as svg_map(env, opt, ...) made it, with the failure cross and a legend
// band appended below the map (the drawing grows by the band's height).
std::string with_legend(const std::string& svg, const world::Environment& env, const SvgMapOptions& opt,
                        const Legend& legend);

}  // namespace deixis::render
