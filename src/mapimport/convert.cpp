#include <fmt/format.h>

#include <stdexcept>

#include "deixis/mapimport/import.hpp"
#include "text.hpp"

namespace deixis::mapimport {

Imported environment_from_grid(const Grid& g, const std::string& name) {
  const Polygons p = polygonize(g);
  Imported im;
  im.env.name = name;
  im.env.boundary = p.boundary;
  for (size_t i = 0; i < p.obstacles.size(); ++i)
    im.env.obstacles.push_back({fmt::format("obstacle_{}", i), p.obstacles[i], true});
  size_t vertices = p.boundary.size();
  for (const auto& o : p.obstacles) vertices += o.size();
  im.notes.push_back(fmt::format(
      "Polygons follow cell edges exactly (straight runs merged): {} obstacles, {} vertices; the boundary is {}.",
      p.obstacles.size(), vertices,
      p.boundary_is_rectangle ? "the grid's rectangle (the free cells are not one simple region; blocked cells on "
                                "the map's edge are obstacles, cut along cell columns into simple pieces)"
                              : "the outline of the free region (blocked cells on the map's edge merge with it)"));
  if (p.pockets_filled > 0)
    im.notes.push_back(fmt::format("{} free cells enclosed by blocked cells (pockets) were made solid.", p.pockets_filled));
  return im;
}

Imported grid_environment(const Grid& g, const std::string& path) {
  try {
    return environment_from_grid(g, stem_name(path));
  } catch (const std::invalid_argument& e) {
    fail(path, 0, 0, e.what());
  }
}

}  // namespace deixis::mapimport
