// Polygon validity with exact predicates. Callers guarantee finite input: in
// Release builds CGAL's own precondition checks are compiled out.
#include <algorithm>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include "cgal_kernel.hpp"
#include "deixis/geometry/polygon.hpp"

namespace deixis::geo {
namespace {
std::vector<cgal::Point> to_points(const Ring& r) {
  std::vector<cgal::Point> pts;
  pts.reserve(r.size());
  for (const auto& p : r) pts.emplace_back(p.x(), p.y());
  return pts;
}
}  // namespace

bool is_simple(const Ring& r) {
  if (r.size() < 3) return false;
  const auto pts = to_points(r);
  return CGAL::is_simple_2(pts.begin(), pts.end(), cgal::Kernel());
}

std::vector<std::pair<int, int>> self_intersections(const Ring& r, int max_pairs) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(r.size());
  const auto pts = to_points(r);
  for (int i = 0; i < n; ++i) {
    const cgal::Seg si(pts[i], pts[(i + 1) % n]);
    for (int j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      const cgal::Seg sj(pts[j], pts[(j + 1) % n]);
      if (adjacent) {
        // Adjacent edges share one vertex; they are bad only if they overlap (fold back).
        const auto& shared = (j == i + 1) ? pts[j] : pts[0];
        const auto& p = (j == i + 1) ? pts[i] : pts[1];
        const auto& q = (j == i + 1) ? pts[(j + 1) % n] : pts[n - 1];
        if (CGAL::collinear(p, shared, q) && !CGAL::collinear_are_strictly_ordered_along_line(p, shared, q))
          out.emplace_back(i, j);
      } else if (CGAL::do_intersect(si, sj)) {
        out.emplace_back(i, j);
      }
      if (static_cast<int>(out.size()) >= max_pairs) return out;
    }
  }
  return out;
}

bool ring_inside(const Ring& outer, const Ring& inner) {
  const auto po = to_points(outer);
  // Exact predicates on rounded input: a vertex meant to sit on a slanted wall
  // may land a hair outside it, so "outside" means beyond a tiny tolerance.
  const Box bb = bounding_box(outer);
  const double tol = 1e-9 * std::max({1.0, bb.width(), bb.height()});
  auto outside = [&](double x, double y) {
    if (CGAL::bounded_side_2(po.begin(), po.end(), cgal::Point(x, y), cgal::Kernel()) != CGAL::ON_UNBOUNDED_SIDE)
      return false;
    return distance_to_boundary(outer, x, y) > tol;
  };
  for (const auto& p : inner)
    if (outside(p.x(), p.y())) return false;
  const auto pi = to_points(inner);
  const size_t no = po.size(), ni = pi.size();
  std::vector<double> cuts;
  for (size_t i = 0; i < ni; ++i) {
    const cgal::Seg a(pi[i], pi[(i + 1) % ni]);
    cuts.assign({0.0, 1.0});
    const double dx = a.target().x() - a.source().x(), dy = a.target().y() - a.source().y();
    const double len2 = dx * dx + dy * dy;
    for (size_t j = 0; j < no; ++j) {
      const cgal::Seg b(po[j], po[(j + 1) % no]);
      if (!CGAL::do_intersect(a, b)) continue;
      // Cut edge a wherever it meets wall b: at a proper crossing, else at the
      // ends of b lying on a (the only other common points).
      const auto o1 = CGAL::orientation(b.source(), b.target(), a.source());
      const auto o2 = CGAL::orientation(b.source(), b.target(), a.target());
      const auto o3 = CGAL::orientation(a.source(), a.target(), b.source());
      const auto o4 = CGAL::orientation(a.source(), a.target(), b.target());
      if (o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR &&
          o1 != o2 && o3 != o4) {
        const double bx = b.target().x() - b.source().x(), by = b.target().y() - b.source().y();
        const double ex = b.source().x() - a.source().x(), ey = b.source().y() - a.source().y();
        // Clamped: for an edge nearly along the wall the division is ill-conditioned.
        cuts.push_back(std::clamp((ex * by - ey * bx) / (dx * by - dy * bx), 0.0, 1.0));
        continue;
      }
      for (const auto& q : {b.source(), b.target()})
        if (a.has_on(q))
          cuts.push_back(((q.x() - a.source().x()) * dx + (q.y() - a.source().y()) * dy) / len2);
    }
    // Between cuts a piece of the edge meets no wall, so it is wholly inside,
    // outside or on a wall: its midpoint decides. Touching a wall is allowed
    // (a cupboard against it); a piece outside is not. (Testing only the whole
    // edge's midpoint missed an edge leaving and re-entering through two
    // boundary vertices; rejecting every proper crossing outright rejected an
    // obstacle against a slanted wall whose rounded vertices cross it by 1e-16.)
    std::sort(cuts.begin(), cuts.end());
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] < 1e-12) continue;
      const double t = 0.5 * (cuts[k] + cuts[k + 1]);
      if (outside(a.source().x() + t * dx, a.source().y() + t * dy)) return false;
    }
  }
  return true;
}

}  // namespace deixis::geo
