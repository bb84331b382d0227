#pragma once
// Polygon measures and predicates on plain doubles.
#include <string>
#include <vector>

#include "deixis/geometry/types.hpp"

namespace deixis::geo {

double signed_area(const Ring& r);  // m^2, > 0 for counter-clockwise
Box bounding_box(const Ring& r);
Box bounding_box(const std::vector<Segment>& s);

// Even-odd point-in-polygon; points exactly on an edge may go either way
// (use distance_to_boundary for on-edge tests).
bool point_in_ring(const Ring& r, double x, double y);
double distance_to_boundary(const Ring& r, double x, double y);  // m

void append_edges(const Ring& r, std::vector<Segment>& out);

// Exact-predicate checks (CGAL, in one translation unit). Inputs must be finite.
bool is_simple(const Ring& r);
// Index pairs of non-adjacent edges that intersect (edge i runs from vertex i to i+1).
std::vector<std::pair<int, int>> self_intersections(const Ring& r, int max_pairs = 4);
// True when every vertex of `inner` is inside or on `outer` and no edges cross properly.
bool ring_inside(const Ring& outer, const Ring& inner);

}  // namespace deixis::geo
