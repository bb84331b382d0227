// Exact polygons of occupancy grids: cell edges, simple rings, pockets, merged runs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "deixis/common/rng.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/mapimport/grid.hpp"
#include "deixis/world/validate.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::mapimport {
namespace {

// Rows as drawn, top row first: '#' blocked, '.' free.
Grid grid(const std::vector<std::string>& rows, double cell = 1.0) {
  Grid g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  g.cell_size = cell;
  g.blocked.assign(static_cast<size_t>(g.width) * g.height, 0);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) g.set(c, g.height - 1 - r, rows[static_cast<size_t>(r)][static_cast<size_t>(c)] == '#');
  return g;
}

geo::Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Free area (boundary minus obstacles) equals the free cells': nothing lost, nothing added.
void expect_exact_area(const Polygons& p, long free_cells, double cell = 1.0) {
  double a = std::abs(geo::signed_area(p.boundary));
  for (const auto& o : p.obstacles) a -= std::abs(geo::signed_area(o));
  EXPECT_NEAR(a, free_cells * cell * cell, 1e-9);
}

// Every ring simple, and the whole a valid environment.
void expect_valid(const Polygons& p) {
  world::Environment env;
  env.name = "t";
  env.boundary = p.boundary;
  for (const auto& o : p.obstacles) {
    EXPECT_TRUE(geo::is_simple(o));
    env.obstacles.push_back({"o", o, true});
  }
  for (size_t i = 0; i < env.obstacles.size(); ++i) env.obstacles[i].id = "o" + std::to_string(i);
  EXPECT_TRUE(geo::is_simple(p.boundary));
  const auto d = world::validate(env);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d[0].path + ": " + d[0].message);
}

TEST(Polygonize, BlockedRectangleGivesThatRectangle) {
  const auto p = polygonize(grid({"........",
                                  "..###...",
                                  "..###...",
                                  "........"}));
  EXPECT_EQ(p.boundary, rect(0, 0, 8, 4));
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0], rect(2, 1, 5, 3));  // 4 corners: the straight runs are merged
  EXPECT_FALSE(p.boundary_is_rectangle);
  expect_exact_area(p, 26);
  expect_valid(p);
}

TEST(Polygonize, DiagonalTouchGivesTwoSimplePolygons) {
  const auto p = polygonize(grid({".....",
                                  "..#..",
                                  ".#...",
                                  "....."}));
  ASSERT_EQ(p.obstacles.size(), 2u);
  EXPECT_EQ(p.obstacles[0], rect(1, 1, 2, 2));
  EXPECT_EQ(p.obstacles[1], rect(2, 2, 3, 3));
  expect_exact_area(p, 18);
  expect_valid(p);
}

TEST(Polygonize, OneObstacleTouchingItselfAtACornerIsCutIntoSimpleRings) {
  // The cells around the free cell at row 2, column 2 touch each other diagonally at its top-left.
  const auto p = polygonize(grid({"......",
                                  "..#...",
                                  ".#.#..",
                                  ".###..",
                                  "......"}));
  EXPECT_GE(p.obstacles.size(), 2u);
  expect_exact_area(p, 30 - 6);
  expect_valid(p);
}

TEST(Polygonize, EnclosedFreePocketIsDropped) {
  const auto p = polygonize(grid({".......",
                                  ".###...",
                                  ".#.#...",
                                  ".###...",
                                  "......."}));
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0], rect(1, 1, 4, 4));
  EXPECT_EQ(p.pockets_filled, 1);
  expect_exact_area(p, 35 - 9);
}

TEST(Polygonize, WallsOnTheMapEdgeMergeWithTheBoundary) {
  const auto p = polygonize(grid({"######",
                                  "#....#",
                                  "#..###",
                                  "######"}));
  EXPECT_EQ(p.boundary, (geo::Ring{{1, 1}, {3, 1}, {3, 2}, {5, 2}, {5, 3}, {1, 3}}));
  EXPECT_TRUE(p.obstacles.empty());
  expect_exact_area(p, 6);
  expect_valid(p);
}

TEST(Polygonize, SeveralFreeRegionsKeepEveryFreeCell) {
  // A wall from edge to edge splits the free space in two; a room is walled off entirely.
  const auto p = polygonize(grid({"##########",
                                  "#...#....#",
                                  "#...#.##.#",
                                  "#...#.##.#",
                                  "#...#....#",
                                  "#####.####",
                                  "#...#....#",
                                  "##########"}));
  EXPECT_TRUE(p.boundary_is_rectangle);
  EXPECT_EQ(p.boundary, rect(0, 0, 10, 8));
  long free = 0;
  for (const char* r : {"#...#....#", "#...#.##.#", "#...#.##.#", "#...#....#", "#####.####", "#...#....#"})
    for (const char* c = r; *c; ++c) free += *c == '.';
  EXPECT_EQ(p.free_cells, free);
  expect_exact_area(p, free);
  expect_valid(p);
}

TEST(Polygonize, GridPlacementScalesAndShifts) {
  Grid g = grid({"....", ".#..", "...."}, 0.05);
  g.origin = {-10, 2};
  const auto p = polygonize(g);
  ASSERT_EQ(p.obstacles.size(), 1u);
  const geo::Ring expect = {{-9.95, 2.05}, {-9.9, 2.05}, {-9.9, 2.1}, {-9.95, 2.1}};
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR((p.obstacles[0][i] - expect[i]).norm(), 0, 1e-12);
}

TEST(Polygonize, NoFreeCellIsAnError) { EXPECT_THROW(polygonize(grid({"##", "##"})), std::invalid_argument); }

TEST(Cleanup, SpecksBelowTheAreaBecomeFree) {
  Grid g = grid({"........",
                 ".#...##.",
                 ".....##.",
                 "........"});
  EXPECT_EQ(remove_specks(g, 2.0), 1);  // the single cell (1 m^2); the 2 x 2 block (4 m^2) stays
  EXPECT_FALSE(g.at(1, 2));
  EXPECT_TRUE(g.at(5, 2));
}

TEST(Cleanup, GapsUpToTheWidthAreClosed) {
  Grid g = grid({"##..##...##",
                 "##..##...##"}, 0.1);
  close_gaps(g, 0.2);  // half-width 1 cell: closes 2-cell gaps, not 3-cell ones
  EXPECT_TRUE(g.at(2, 0) && g.at(3, 0));
  EXPECT_FALSE(g.at(7, 0));
}

}  // namespace
}  // namespace deixis::mapimport

namespace deixis::mapimport {
namespace {

// Random grids (fixed seeds): every ring simple, the whole valid, and the free area exactly the kept cells'.
TEST(Polygonize, RandomGridsGiveValidExactEnvironments) {
  Rng rng(11);
  int rectangles = 0;
  for (int t = 0; t < 400; ++t) {
    Grid g;
    g.width = 4 + static_cast<int>(rng.uniform() * 14);
    g.height = 4 + static_cast<int>(rng.uniform() * 10);
    const double density = 0.2 + 0.5 * rng.uniform();
    g.blocked.resize(static_cast<size_t>(g.width) * g.height);
    for (auto& b : g.blocked) b = rng.uniform() < density;
    g.blocked[0] = 0;  // at least one free cell
    SCOPED_TRACE(t);
    const auto p = polygonize(g);
    rectangles += p.boundary_is_rectangle;
    expect_exact_area(p, p.free_cells);
    long free = 0;
    for (auto b : g.blocked) free += b == 0;
    EXPECT_EQ(p.free_cells + p.pockets_filled, free);
    expect_valid(p);
    if (HasFailure()) break;
  }
  EXPECT_GT(rectangles, 50);  // both kinds of boundary were exercised
}

}  // namespace
}  // namespace deixis::mapimport
