// Exact shortest paths of a disc among polygonal walls: the tangent graph.
//
// Free space eroded by r is bounded by offset edges (straight) and r-arcs
// around the convex corners of the walls (a corner where the free space turns
// more than 180 degrees). A shortest path is taut: straight legs that leave and
// join those arcs tangentially, and pieces of arc. So the graph's nodes are
// tangent points on the corner circles and its edges are (a) collision-free
// bitangents between two circles, whose tangent points must lie on the part of
// each circle that bounds the C-space (the corner's wedge between its two edge
// normals), and (b) arcs between consecutive tangent points on one circle.
// An offset edge is itself the bitangent of its two end circles. Plain doubles
// throughout: no CGAL needed (docs/reference-path.md says why).
#include "deixis/geometry/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "deixis/common/error.hpp"
#include "deixis/geometry/polygon.hpp"
#include "deixis/geometry/primitives.hpp"
#include "deixis/geometry/wall_index.hpp"

namespace deixis::geo {
namespace {

constexpr double kAngleTol = 1e-9;  // rad: tangent points this far outside a wedge still count
constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest angular step of a drawn arc for a bulge of kArcBulge * r:
// r / cos(step / 2) - r <= kArcBulge * r.
const double kArcStep = 2.0 * std::acos(1.0 / (1.0 + kArcBulge));

// A convex corner: the r-circle about `c`, of which only the wedge from
// direction n_lo counter-clockwise by `span` (< pi) bounds the C-space.
struct Corner {
  Vec2 c;
  Vec2 n_lo, n_hi;  // unit edge normals (towards free space) at the wedge's ends
  double span = 0;  // rad, in (0, pi)
  Segment e_in, e_out;
  bool crowded = false;  // another wall comes within (2 + bulge) r: arcs need checking
};

struct Node {
  Vec2 p;           // tangent point (m)
  int corner = -1;  // -1 for a query point (start or goal)
  double rel = 0;   // rad along the wedge from n_lo, in [0, span]
};

struct Edge {
  std::uint32_t to;
  double w;  // m
};

using NodePairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Undirected CSR adjacency over `n` node ids: a leg weighs its length, an arc
// r times the angle it turns. Per node, legs come first, then arcs, each in
// list order (Dijkstra's ties follow this order).
template <class NodeAt>
void build_adjacency(std::size_t n, const NodePairs& legs, const NodePairs& arcs, double r, const NodeAt& node,
                     std::vector<std::uint32_t>& start, std::vector<Edge>& adj) {
  start.assign(n + 1, 0);
  for (const auto& [a, b] : legs) ++start[a + 1], ++start[b + 1];
  for (const auto& [a, b] : arcs) ++start[a + 1], ++start[b + 1];
  for (size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  adj.resize(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  auto link = [&](std::uint32_t a, std::uint32_t b, double w) {
    adj[fill[a]++] = {b, w};
    adj[fill[b]++] = {a, w};
  };
  for (const auto& [a, b] : legs) link(a, b, (node(a).p - node(b).p).norm());
  for (const auto& [a, b] : arcs) link(a, b, r * std::abs(node(a).rel - node(b).rel));
}

Vec2 left_normal(Vec2 d) { return {-d.y(), d.x()}; }
double cross2(Vec2 a, Vec2 b) { return a.x() * b.y() - a.y() * b.x(); }

// Unit direction u from a corner's centre: inside its wedge? (span < pi, so
// the wedge is the intersection of two half-planes.)
bool in_wedge(const Corner& k, Vec2 u) { return cross2(k.n_lo, u) >= -kAngleTol && cross2(u, k.n_hi) >= -kAngleTol; }
// Its angle along the wedge from n_lo (rad, in [0, span]).
double wedge_rel(const Corner& k, Vec2 u) {
  return std::clamp(std::atan2(cross2(k.n_lo, u), k.n_lo.dot(u)), 0.0, k.span);
}

Ring cleaned(const Ring& in, bool ccw) {
  Ring r;
  r.reserve(in.size());
  for (const auto& p : in) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw contract_violation("build_free_space: non-finite vertex");
    if (r.empty() || p != r.back()) r.push_back(p);
  }
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  if (r.size() >= 3 && (signed_area(r) > 0) != ccw) std::reverse(r.begin(), r.end());
  return r;
}

}  // namespace

struct FreeSpace::Impl {
  double r = 0;
  Ring boundary;                // counter-clockwise
  std::vector<Ring> obstacles;  // clockwise: free space on the left of every edge
  std::vector<Box> obstacle_boxes;
  WallIndex index;
  std::vector<Corner> corners;
  std::vector<Node> nodes;
  std::vector<std::uint32_t> adj_start;  // CSR over nodes
  std::vector<Edge> adj;
  std::vector<std::uint32_t> corner_start;  // corner k's nodes: ids [start[k], start[k+1]), by rel
  std::size_t bitangents = 0;

  bool has_room(Vec2 p) const {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
    if (!point_in_ring(boundary, p.x(), p.y())) return false;
    for (size_t i = 0; i < obstacles.size(); ++i)
      if (obstacle_boxes[i].contains(p.x(), p.y()) && point_in_ring(obstacles[i], p.x(), p.y())) return false;
    return index.nearest_distance(p.x(), p.y(), r) >= r - kClearanceTol;
  }

  // A straight leg keeps >= r - tol from every wall.
  bool leg_clear(Vec2 a, Vec2 b) const {
    // The centre line crossing a wall is the common, cheap rejection.
    if (!index.segment_clear(a.x(), a.y(), b.x(), b.y())) return false;
    // Then the capsule, in pieces so each grid query stays local.
    const double len = (b - a).norm();
    const double piece = std::max(index.cell_size(), r);
    const int n = std::max(1, static_cast<int>(std::ceil(len / piece)));
    Vec2 p = a;
    for (int i = 1; i <= n; ++i) {
      const Vec2 q = i == n ? b : Vec2(a + (b - a) * (static_cast<double>(i) / n));
      if (index.capsule_clearance(p.x(), p.y(), q.x(), q.y(), r) < r - kClearanceTol) return false;
      p = q;
    }
    return true;
  }

  // The drawn arc from tangent point pa (rel a) to pb (rel b) on corner k:
  // the circumscribed tangent polyline's inner vertices, in travel order.
  void arc_vertices(const Corner& k, double a, double b, std::vector<Vec2>& out) const {
    const double lo = std::min(a, b), hi = std::max(a, b);
    if (!(hi > lo)) return;
    const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / kArcStep)));
    const double step = (hi - lo) / n;
    const double R = r / std::cos(0.5 * step);
    const size_t first = out.size();
    for (int i = 0; i < n; ++i) {
      const double t = lo + (i + 0.5) * step;
      // Rotate n_lo counter-clockwise by t.
      const double ct = std::cos(t), st = std::sin(t);
      const Vec2 u(k.n_lo.x() * ct - k.n_lo.y() * st, k.n_lo.x() * st + k.n_lo.y() * ct);
      out.push_back(k.c + R * u);
    }
    if (a > b) std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  }

  // The drawn arc between two nodes of one corner keeps >= r - tol from every wall.
  bool arc_clear(const Node& na, const Node& nb) const {
    const Corner& k = corners[na.corner];
    if (!k.crowded || na.rel == nb.rel) return true;
    std::vector<Vec2> pts{na.p};
    arc_vertices(k, na.rel, nb.rel, pts);
    pts.push_back(nb.p);
    for (size_t i = 0; i + 1 < pts.size(); ++i)
      if (index.capsule_clearance(pts[i].x(), pts[i].y(), pts[i + 1].x(), pts[i + 1].y(), r) < r - kClearanceTol)
        return false;
    return true;
  }

  // Tangent points from p to corner k's circle that lie in its wedge (0-2);
  // their `rel` is left for the caller (wedge_rel) once a leg proves clear.
  int point_tangents(Vec2 p, int k, Node out[2]) const {
    const Corner& c = corners[k];
    const Vec2 v = p - c.c;
    // Both tangent points face p: a wedge looking away has none.
    const double slack = kAngleTol * (std::abs(v.x()) + std::abs(v.y()));
    if (c.n_lo.dot(v) < -slack && c.n_hi.dot(v) < -slack) return 0;
    const double d = v.norm();
    int m = 0;
    if (d <= r * (1 + 1e-12)) {  // p on the circle (it has room, so not inside)
      if (d == 0) return 0;
      const Vec2 u = v / d;
      if (in_wedge(c, u)) out[m++] = {c.c + r * u, k, 0};
      return m;
    }
    const Vec2 w = v / d;
    const double cs = r / d, sn = std::sqrt(std::max(0.0, 1 - cs * cs));
    for (double s : {1.0, -1.0}) {
      const Vec2 u(w.x() * cs - s * w.y() * sn, s * w.x() * sn + w.y() * cs);
      if (in_wedge(c, u)) out[m++] = {c.c + r * u, k, 0};
    }
    return m;
  }
};

double FreeSpace::radius() const { return impl_ ? impl_->r : 0.0; }
bool FreeSpace::has_room(Vec2 p) const { return impl_ && impl_->has_room(p); }
double FreeSpace::clearance(Vec2 p) const { return impl_ ? impl_->index.nearest_distance(p.x(), p.y()) : kInf; }
const WallIndex& FreeSpace::walls() const {
  static const WallIndex empty;
  return impl_ ? impl_->index : empty;
}
std::size_t FreeSpace::corner_count() const { return impl_ ? impl_->corners.size() : 0; }
std::size_t FreeSpace::edge_count() const { return impl_ ? impl_->bitangents : 0; }
std::size_t FreeSpace::node_count() const { return impl_ ? impl_->nodes.size() : 0; }

const char* to_string(PathStatus s) {
  switch (s) {
    case PathStatus::reachable: return "reachable";
    case PathStatus::start_blocked: return "start_blocked";
    case PathStatus::goal_blocked: return "goal_blocked";
    case PathStatus::disconnected: return "disconnected";
  }
  return "?";
}

// Long (about 130 lines): the tangent graph's construction steps (corners,
// crowded corners, bitangents, renumbering, arcs, adjacency) in order, each
// commented; they share the node and leg lists being built.
FreeSpace build_free_space(const Ring& boundary, const std::vector<Ring>& obstacles, double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw contract_violation("build_free_space: radius must be > 0 and finite, got " + std::to_string(radius));
  auto impl = std::make_shared<FreeSpace::Impl>();
  FreeSpace::Impl& fs = *impl;
  fs.r = radius;
  fs.boundary = cleaned(boundary, true);
  if (fs.boundary.size() < 3) throw contract_violation("build_free_space: boundary needs >= 3 distinct vertices");
  for (const auto& o : obstacles) {
    Ring ring = cleaned(o, false);
    if (ring.size() < 3) continue;
    fs.obstacle_boxes.push_back(bounding_box(ring));
    fs.obstacles.push_back(std::move(ring));
  }
  std::vector<Segment> walls;
  append_edges(fs.boundary, walls);
  for (const auto& o : fs.obstacles) append_edges(o, walls);
  fs.index = WallIndex(std::move(walls));

  // Convex corners: with free space on the left of every edge, a right turn.
  auto add_corners = [&](const Ring& ring) {
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& a = ring[(i + n - 1) % n];
      const Vec2& v = ring[i];
      const Vec2& b = ring[(i + 1) % n];
      const Vec2 d1 = (v - a).normalized(), d2 = (b - v).normalized();
      if (!(cross2(d1, d2) < -1e-12)) continue;
      Corner k;
      k.c = v;
      k.n_lo = left_normal(d2);
      k.n_hi = left_normal(d1);
      k.span = std::atan2(cross2(k.n_lo, k.n_hi), k.n_lo.dot(k.n_hi));
      k.e_in = {a.x(), a.y(), v.x(), v.y()};
      k.e_out = {v.x(), v.y(), b.x(), b.y()};
      fs.corners.push_back(k);
    }
  };
  add_corners(fs.boundary);
  for (const auto& o : fs.obstacles) add_corners(o);

  // Crowded corners: a wall other than the corner's own two edges within
  // (2 + bulge) r may cut its arc. Elsewhere an arc is clear by construction:
  // its points lie in the corner's Voronoi wedge at >= r from the corner.
  const double reach = (2 + kArcBulge) * radius + 1e-9;
  auto same = [](const Segment& s, const Segment& e) {
    return (s.ax == e.ax && s.ay == e.ay && s.bx == e.bx && s.by == e.by) ||
           (s.ax == e.bx && s.ay == e.by && s.bx == e.ax && s.by == e.ay);
  };
  for (auto& k : fs.corners) {
    const Box q{k.c.x() - reach, k.c.y() - reach, k.c.x() + reach, k.c.y() + reach};
    fs.index.for_each_in_box(q, [&](const Segment& s) {
      if (k.crowded || same(s, k.e_in) || same(s, k.e_out)) return;
      if (dist2_point_segment(k.c.x(), k.c.y(), s) < reach * reach) k.crowded = true;
    });
  }

  // Bitangents between every pair of circles whose tangent points both lie in
  // their wedges, kept when the leg is collision-free.
  NodePairs legs;
  const int nc = static_cast<int>(fs.corners.size());
  const double r = radius;
  for (int i = 0; i < nc; ++i) {
    const Corner& ki = fs.corners[i];
    for (int j = i + 1; j < nc; ++j) {
      const Corner& kj = fs.corners[j];
      const Vec2 D = kj.c - ki.c;
      // Every tangent leaves i on the side facing j (and j on the side facing
      // i): skip pairs whose wedges both look away (no square root needed).
      const double slack = kAngleTol * (std::abs(D.x()) + std::abs(D.y()));
      if (ki.n_lo.dot(D) < -slack && ki.n_hi.dot(D) < -slack) continue;
      if (kj.n_lo.dot(D) > slack && kj.n_hi.dot(D) > slack) continue;
      const double d = D.norm();
      if (!(d > 1e-12)) continue;
      const Vec2 u = D / d, n = left_normal(u);
      Vec2 dir_i[4], dir_j[4];
      int m = 0;
      dir_i[m] = n, dir_j[m++] = n;  // outer tangents: same side of both circles
      dir_i[m] = -n, dir_j[m++] = -n;
      if (d >= 2 * r) {  // inner tangents cross between the circles (a gap of exactly 2r passes)
        const double cs = 2 * r / d, sn = std::sqrt(std::max(0.0, 1 - cs * cs));
        for (double s : {1.0, -1.0}) {
          const Vec2 w = cs * u + s * sn * n;
          dir_i[m] = w, dir_j[m++] = -w;
        }
      }
      for (int t = 0; t < m; ++t) {
        if (!in_wedge(ki, dir_i[t]) || !in_wedge(kj, dir_j[t])) continue;
        const Vec2 pi = ki.c + r * dir_i[t], pj = kj.c + r * dir_j[t];
        if (!fs.leg_clear(pi, pj)) continue;
        const auto a = static_cast<std::uint32_t>(fs.nodes.size());
        fs.nodes.push_back({pi, i, wedge_rel(ki, dir_i[t])});
        fs.nodes.push_back({pj, j, wedge_rel(kj, dir_j[t])});
        legs.emplace_back(a, a + 1);
      }
    }
  }
  fs.bitangents = legs.size();

  // Renumber the nodes corner by corner in wedge order (a corner's nodes are
  // then one id range, and arcs join neighbouring ids: better locality for
  // Dijkstra); arcs join neighbours.
  fs.corner_start.assign(nc + 1, 0);
  for (const auto& nd : fs.nodes) ++fs.corner_start[nd.corner + 1];
  for (int i = 0; i < nc; ++i) fs.corner_start[i + 1] += fs.corner_start[i];
  {
    std::vector<std::uint32_t> order(fs.nodes.size());
    std::vector<std::uint32_t> fill(fs.corner_start.begin(), fs.corner_start.end() - 1);
    for (std::uint32_t v = 0; v < fs.nodes.size(); ++v) order[fill[fs.nodes[v].corner]++] = v;
    for (int i = 0; i < nc; ++i)
      std::sort(order.begin() + fs.corner_start[i], order.begin() + fs.corner_start[i + 1],
                [&](std::uint32_t x, std::uint32_t y) {
                  return fs.nodes[x].rel < fs.nodes[y].rel || (fs.nodes[x].rel == fs.nodes[y].rel && x < y);
                });
    std::vector<std::uint32_t> new_id(order.size());
    std::vector<Node> sorted(order.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) new_id[order[k]] = k, sorted[k] = fs.nodes[order[k]];
    fs.nodes = std::move(sorted);
    for (auto& [a, b] : legs) a = new_id[a], b = new_id[b];
  }
  NodePairs arcs;
  for (int i = 0; i < nc; ++i)
    for (std::uint32_t v = fs.corner_start[i]; v + 1 < fs.corner_start[i + 1]; ++v)
      if (fs.arc_clear(fs.nodes[v], fs.nodes[v + 1])) arcs.emplace_back(v, v + 1);

  build_adjacency(fs.nodes.size(), legs, arcs, r, [&](std::uint32_t v) -> const Node& { return fs.nodes[v]; },
                  fs.adj_start, fs.adj);

  FreeSpace out;
  out.impl_ = std::move(impl);
  return out;
}

namespace {

// Long (about 150 lines): attaching query points, the extra legs and arcs,
// and the search share index arithmetic over one id space (base nodes,
// then query nodes); the hot loop stays in one place with plain doubles.
// A query: the base graph plus the query points (starts, then goals) with
// their tangent points, each attached once; then one Dijkstra per start (A*
// for a lone pair). Query points are sinks: a path never runs through another.
std::vector<std::vector<ReferencePath>> solve(const FreeSpace::Impl& fs, const std::vector<Vec2>& starts,
                                              const std::vector<Vec2>& goals) {
  std::vector<std::vector<ReferencePath>> out(starts.size(), std::vector<ReferencePath>(goals.size()));
  const auto nb = static_cast<std::uint32_t>(fs.nodes.size());
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<Node> extra;  // ids nb + i
  NodePairs legs, arcs;
  auto add = [&](const Node& n) {
    extra.push_back(n);
    return nb + static_cast<std::uint32_t>(extra.size() - 1);
  };
  auto node = [&](std::uint32_t v) -> const Node& { return v < nb ? fs.nodes[v] : extra[v - nb]; };

  std::vector<std::vector<std::uint32_t>> on_corner(fs.corners.size());  // query tangent nodes
  auto attach = [&](Vec2 p) {
    const std::uint32_t q = add({p, -1, 0});
    for (int k = 0; k < static_cast<int>(fs.corners.size()); ++k) {
      Node t[2];
      const int m = fs.point_tangents(p, k, t);
      for (int i = 0; i < m; ++i) {
        if (!fs.leg_clear(p, t[i].p)) continue;
        t[i].rel = wedge_rel(fs.corners[k], (t[i].p - fs.corners[k].c) / fs.r);
        const std::uint32_t v = add(t[i]);
        legs.emplace_back(q, v);
        on_corner[k].push_back(v);
      }
    }
    return q;
  };
  std::vector<std::uint32_t> start_node(starts.size(), kNone), goal_node(goals.size(), kNone);
  for (size_t s = 0; s < starts.size(); ++s) {
    if (fs.has_room(starts[s])) {
      start_node[s] = attach(starts[s]);
    } else {
      for (auto& p : out[s]) p.status = PathStatus::start_blocked;
    }
  }
  for (size_t g = 0; g < goals.size(); ++g) {
    if (fs.has_room(goals[g])) {
      goal_node[g] = attach(goals[g]);
    } else {
      for (size_t s = 0; s < starts.size(); ++s)
        if (start_node[s] != kNone) out[s][g].status = PathStatus::goal_blocked;
    }
  }
  // Straight start-goal legs (the tangent graph holds only corner-to-corner ones).
  for (size_t s = 0; s < starts.size(); ++s)
    for (size_t g = 0; g < goals.size(); ++g)
      if (start_node[s] != kNone && goal_node[g] != kNone && fs.leg_clear(starts[s], goals[g]))
        legs.emplace_back(start_node[s], goal_node[g]);

  // Arcs from each query tangent point to its neighbours along the circle.
  for (size_t k = 0; k < on_corner.size(); ++k) {
    if (on_corner[k].empty()) continue;
    std::vector<std::uint32_t> all(on_corner[k]);
    for (std::uint32_t v = fs.corner_start[k]; v < fs.corner_start[k + 1]; ++v) all.push_back(v);
    std::sort(all.begin(), all.end(), [&](std::uint32_t x, std::uint32_t y) {
      return node(x).rel < node(y).rel || (node(x).rel == node(y).rel && x < y);
    });
    for (size_t i = 0; i + 1 < all.size(); ++i) {
      if (all[i] < nb && all[i + 1] < nb) continue;  // base arc, already in the graph
      if (fs.arc_clear(node(all[i]), node(all[i + 1]))) arcs.emplace_back(all[i], all[i + 1]);
    }
  }

  // Query edges as a CSR over all node ids.
  const auto total = static_cast<std::uint32_t>(nb + extra.size());
  std::vector<std::uint32_t> xs;
  std::vector<Edge> xadj;
  build_adjacency(total, legs, arcs, fs.r, node, xs, xadj);
  std::vector<char> is_query(total, 0);  // 1 start, 2 goal
  for (auto v : start_node)
    if (v != kNone) is_query[v] = 1;
  for (auto v : goal_node)
    if (v != kNone) is_query[v] = 2;
  size_t live_goals = 0;
  for (auto v : goal_node) live_goals += v != kNone;

  std::vector<double> dist(total, kInf);
  std::vector<std::uint32_t> pred(total, kNone);
  std::vector<char> done(total, 0);
  std::vector<std::uint32_t> touched;
  using Item = std::pair<double, std::uint32_t>;
  for (size_t s = 0; s < starts.size(); ++s) {
    const std::uint32_t src = start_node[s];
    if (src == kNone || live_goals == 0) continue;
    // A* towards a lone goal: the straight distance is a consistent heuristic
    // (every edge is at least as long as its chord).
    const bool astar = live_goals == 1 && goals.size() == 1;
    const Vec2 target = goals[0];
    auto h = [&](std::uint32_t v) { return astar ? (node(v).p - target).norm() : 0.0; };
    for (auto v : touched) dist[v] = kInf, pred[v] = kNone, done[v] = 0;
    touched.clear();
    std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
    dist[src] = 0;
    touched.push_back(src);
    pq.push({h(src), src});
    size_t settled_goals = 0;
    while (!pq.empty() && settled_goals < live_goals) {
      const std::uint32_t u = pq.top().second;
      pq.pop();
      if (done[u]) continue;
      done[u] = 1;
      if (is_query[u] && u != src) {
        settled_goals += is_query[u] == 2;
        continue;
      }
      auto relax = [&](const Edge& e) {
        const double nd = dist[u] + e.w;
        if (nd < dist[e.to]) {
          if (dist[e.to] == kInf) touched.push_back(e.to);
          dist[e.to] = nd;
          pred[e.to] = u;
          pq.push({nd + h(e.to), e.to});
        }
      };
      if (u < nb)
        for (std::uint32_t i = fs.adj_start[u]; i < fs.adj_start[u + 1]; ++i) relax(fs.adj[i]);
      for (std::uint32_t i = xs[u]; i < xs[u + 1]; ++i) relax(xadj[i]);
    }

    for (size_t g = 0; g < goals.size(); ++g) {
      const std::uint32_t t = goal_node[g];
      if (t == kNone) continue;
      ReferencePath& rp = out[s][g];
      if (!(dist[t] < kInf)) {
        rp.status = PathStatus::disconnected;
        continue;
      }
      rp.reachable = true;
      rp.status = PathStatus::reachable;
      rp.length_m = dist[t];
      std::vector<std::uint32_t> chain;
      for (std::uint32_t v = t; v != kNone; v = pred[v]) chain.push_back(v);
      std::reverse(chain.begin(), chain.end());
      rp.points.push_back(node(chain[0]).p);
      for (size_t i = 1; i < chain.size(); ++i) {
        const Node& a = node(chain[i - 1]);
        const Node& b = node(chain[i]);
        if (a.corner >= 0 && a.corner == b.corner) fs.arc_vertices(fs.corners[a.corner], a.rel, b.rel, rp.points);
        if (b.p != rp.points.back()) rp.points.push_back(b.p);
      }
      if (rp.points.size() == 1) rp.points.push_back(rp.points[0]);  // from == to
    }
  }
  return out;
}

std::vector<std::vector<ReferencePath>> blocked(size_t ns, size_t ng) {
  std::vector<std::vector<ReferencePath>> out(ns, std::vector<ReferencePath>(ng));
  for (auto& row : out)
    for (auto& p : row) p.status = PathStatus::start_blocked;
  return out;
}

}  // namespace

ReferencePath shortest_path(const FreeSpace& fs, Vec2 from, Vec2 to) {
  if (!fs.impl()) return blocked(1, 1)[0][0];
  return solve(*fs.impl(), {from}, {to})[0][0];
}

std::vector<ReferencePath> shortest_paths(const FreeSpace& fs, Vec2 from, const std::vector<Vec2>& goals) {
  if (!fs.impl()) return blocked(1, goals.size())[0];
  return solve(*fs.impl(), {from}, goals)[0];
}

std::vector<std::vector<ReferencePath>> path_matrix(const FreeSpace& fs, const std::vector<Vec2>& starts,
                                                    const std::vector<Vec2>& goals) {
  if (!fs.impl()) return blocked(starts.size(), goals.size());
  return solve(*fs.impl(), starts, goals);
}

}  // namespace deixis::geo
