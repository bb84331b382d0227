#pragma once
// Occupancy grids and their exact conversion to the catalog's polygons.
// Cells are squares on a regular lattice; every output vertex is a lattice
// point, so obstacles follow cell edges exactly (docs/import.md).
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/geometry/types.hpp"

namespace deixis::mapimport {

// Row 0 is the bottom row (y grows upward); cell (c, r) covers
// [c, c + 1] x [r, r + 1] in cell units before placement.
struct Grid {
  int width = 0, height = 0;         // cells
  std::vector<std::uint8_t> blocked; // width * height, row-major from the bottom row; 1 = blocked
  double cell_size = 1.0;            // m
  geo::Vec2 origin{0, 0};            // m: where the lower-left corner of cell (0, 0) lies
  double yaw = 0.0;                  // rad: rotation of the grid about `origin`

  bool at(int c, int r) const { return blocked[static_cast<size_t>(r) * width + c] != 0; }
  void set(int c, int r, bool b) { blocked[static_cast<size_t>(r) * width + c] = b ? 1 : 0; }
  // Lattice point (i, j) in metres.
  geo::Vec2 point(double i, double j) const;
  // Centre of cell (c, r) in metres.
  geo::Vec2 cell_centre(int c, int r) const { return point(c + 0.5, r + 0.5); }
};

struct Polygons {
  geo::Ring boundary;              // the free region's outline, or the grid's rectangle
  std::vector<geo::Ring> obstacles;
  bool boundary_is_rectangle = false;  // true when the free region could not be one simple outline
  long pockets_filled = 0;         // free cells enclosed by blocked cells, made solid (cells)
  long free_cells = 0;             // free cells kept
};

// Exact polygons of a grid: blocked cells 4-connected to the map's edge merge
// with the boundary when the rest is one simple region (else the boundary is
// the grid's rectangle and those cells become obstacles, cut along cell
// columns into simple pieces); other blocked regions are obstacles with their
// enclosed free pockets filled; cells touching only at a corner are separate
// polygons; collinear runs are merged. Throws std::invalid_argument when
// no cell is free.
Polygons polygonize(const Grid& g);

// Blocked regions (4-connected) smaller than min_area_m2 become free.
// Returns the number of cells changed.
long remove_specks(Grid& g, double min_area_m2);
// Morphological closing with a square of half-width floor(width_m / (2 cell)):
// closes every free gap of at most that many cells times two. Returns cells changed.
long close_gaps(Grid& g, double width_m);

}  // namespace deixis::mapimport
