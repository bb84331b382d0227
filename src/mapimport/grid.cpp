#include "deixis/mapimport/grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace deixis::mapimport {

geo::Vec2 Grid::point(double i, double j) const {
  const double x = i * cell_size, y = j * cell_size;
  if (yaw == 0.0) return {origin.x() + x, origin.y() + y};
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {origin.x() + c * x - s * y, origin.y() + s * x + c * y};
}

namespace {

using Idx = std::size_t;

struct Edge {
  int piece;
  std::uint64_t from, to;  // lattice vertex keys j * (W + 1) + i
};

// A lattice vertex (i, j) where two diagonal cells are in the set and the other two are not:
// a ring through it would touch itself.
template <class In>
bool pinch_at(int i, int j, In in) {
  const bool sw = in(i - 1, j - 1), se = in(i, j - 1), nw = in(i - 1, j), ne = in(i, j);
  return (sw && ne && !se && !nw) || (se && nw && !sw && !ne);
}

class Tracer {
 public:
  explicit Tracer(const Grid& g) : g_(g), W_(g.width), H_(g.height) {}

  // Outer outline of each piece (piece[idx] >= 0), counter-clockwise, collinear runs merged.
  // Pieces are hole-free and pinch-free, so each has exactly one loop; should one have
  // more, the largest is its outline.
  std::vector<geo::Ring> outlines(const std::vector<int>& piece, int n_pieces) const {
    std::vector<Edge> edges;
    auto same = [&](int c, int r, int p) {
      return c >= 0 && r >= 0 && c < W_ && r < H_ && piece[static_cast<Idx>(r) * W_ + c] == p;
    };
    for (int r = 0; r < H_; ++r)
      for (int c = 0; c < W_; ++c) {
        const int p = piece[static_cast<Idx>(r) * W_ + c];
        if (p < 0) continue;
        // The piece is on the left of every edge: counter-clockwise around it.
        if (!same(c, r - 1, p)) edges.push_back({p, key(c, r), key(c + 1, r)});
        if (!same(c + 1, r, p)) edges.push_back({p, key(c + 1, r), key(c + 1, r + 1)});
        if (!same(c, r + 1, p)) edges.push_back({p, key(c + 1, r + 1), key(c, r + 1)});
        if (!same(c - 1, r, p)) edges.push_back({p, key(c, r + 1), key(c, r)});
      }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return std::tie(a.piece, a.from) < std::tie(b.piece, b.from); });
    std::vector<geo::Ring> out(static_cast<size_t>(n_pieces));
    std::vector<double> best_area(static_cast<size_t>(n_pieces), -1.0);
    std::vector<char> used(edges.size(), 0);
    size_t begin = 0;
    while (begin < edges.size()) {
      size_t end = begin;
      while (end < edges.size() && edges[end].piece == edges[begin].piece) ++end;
      const int p = edges[begin].piece;
      for (size_t s = begin; s < end; ++s) {
        if (used[s]) continue;
        std::vector<std::uint64_t> loop;
        size_t e = s;
        while (!used[e]) {
          used[e] = 1;
          loop.push_back(edges[e].from);
          const auto it = std::lower_bound(edges.begin() + static_cast<long>(begin), edges.begin() + static_cast<long>(end),
                                           edges[e].to, [](const Edge& x, std::uint64_t k) { return x.from < k; });
          if (it == edges.begin() + static_cast<long>(end) || it->from != edges[e].to) break;  // cannot happen on a closed outline
          e = static_cast<size_t>(it - edges.begin());
          // A pinch (two edges leaving one vertex) would pick either; pieces have none.
          while (used[e] && e + 1 < end && edges[e + 1].from == edges[e].from) ++e;
        }
        geo::Ring ring = merge_collinear(loop);
        double a = 0;
        for (size_t k = 0; k < ring.size(); ++k) {
          const auto& u = ring[k];
          const auto& v = ring[(k + 1) % ring.size()];
          a += u.x() * v.y() - v.x() * u.y();
        }
        if (a > best_area[static_cast<size_t>(p)]) best_area[static_cast<size_t>(p)] = a, out[static_cast<size_t>(p)] = std::move(ring);
      }
      begin = end;
    }
    return out;
  }

 private:
  std::uint64_t key(int i, int j) const { return static_cast<std::uint64_t>(j) * (W_ + 1) + static_cast<std::uint64_t>(i); }
  // Lattice keys -> metres, keeping only the corners (axis-parallel unit edges:
  // a vertex is a corner when its incoming and outgoing directions differ).
  geo::Ring merge_collinear(const std::vector<std::uint64_t>& loop) const {
    const size_t n = loop.size();
    auto ij = [&](std::uint64_t k) {
      return std::pair<long, long>(static_cast<long>(k % (W_ + 1)), static_cast<long>(k / (W_ + 1)));
    };
    geo::Ring ring;
    for (size_t k = 0; k < n; ++k) {
      const auto [pi, pj] = ij(loop[(k + n - 1) % n]);
      const auto [ci, cj] = ij(loop[k]);
      const auto [ni, nj] = ij(loop[(k + 1) % n]);
      if (ci - pi == ni - ci && cj - pj == nj - cj) continue;
      ring.push_back(g_.point(static_cast<double>(ci), static_cast<double>(cj)));
    }
    return ring;
  }

  const Grid& g_;
  int W_, H_;
};

// Labels 4-connected pieces of the cells with cls[idx] > 0: neighbours of the same class,
// except across a cut column (cut[c] for the boundary between columns c - 1 and c).
int label_pieces(int W, int H, const std::vector<int>& cls, const std::vector<std::vector<char>>& cuts,
                 std::vector<int>& piece) {
  piece.assign(cls.size(), -1);
  int n = 0;
  std::vector<Idx> stack;
  for (Idx s = 0; s < cls.size(); ++s) {
    if (cls[s] <= 0 || piece[s] >= 0) continue;
    piece[s] = n;
    stack.push_back(s);
    while (!stack.empty()) {
      const Idx i = stack.back();
      stack.pop_back();
      const int c = static_cast<int>(i % W), r = static_cast<int>(i / W), k = cls[i];
      const auto& cut = cuts[static_cast<size_t>(k)];
      auto visit = [&](int cc, int rr) {
        const Idx j = static_cast<Idx>(rr) * W + cc;
        if (cls[j] == k && piece[j] < 0) piece[j] = n, stack.push_back(j);
      };
      if (c > 0 && !cut[static_cast<size_t>(c)]) visit(c - 1, r);
      if (c + 1 < W && !cut[static_cast<size_t>(c + 1)]) visit(c + 1, r);
      if (r > 0) visit(c, r - 1);
      if (r + 1 < H) visit(c, r + 1);
    }
    ++n;
  }
  return n;
}

}  // namespace

Polygons polygonize(const Grid& g) {
  const int W = g.width, H = g.height;
  if (W <= 0 || H <= 0 || g.blocked.size() != static_cast<size_t>(W) * H)
    throw std::invalid_argument("polygonize: the grid's size does not match its cells");
  const Idx N = static_cast<Idx>(W) * H;
  auto idx = [W](int c, int r) { return static_cast<Idx>(r) * W + c; };
  std::vector<Idx> stack;

  // Blocked cells 4-connected to the map's edge.
  std::vector<char> outer(N, 0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c)
      if ((r == 0 || c == 0 || r == H - 1 || c == W - 1) && g.at(c, r) && !outer[idx(c, r)])
        outer[idx(c, r)] = 1, stack.push_back(idx(c, r));
  while (!stack.empty()) {
    const Idx i = stack.back();
    stack.pop_back();
    const int c = static_cast<int>(i % W), r = static_cast<int>(i / W);
    const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
    for (const auto& q : nb)
      if (q[0] >= 0 && q[1] >= 0 && q[0] < W && q[1] < H && g.at(q[0], q[1]) && !outer[idx(q[0], q[1])])
        outer[idx(q[0], q[1])] = 1, stack.push_back(idx(q[0], q[1]));
  }

  // Free regions (8-connected, the dual of 4-connected walls) that neither reach the map's
  // edge nor touch those edge walls are enclosed by an obstacle: pockets, made solid.
  Polygons out;
  std::vector<char> solid(N, 0);
  for (Idx i = 0; i < N; ++i) solid[i] = g.blocked[i];
  std::vector<int> comp(N, -1);
  std::vector<Idx> members;
  for (Idx s = 0; s < N; ++s) {
    if (g.blocked[s] || comp[s] >= 0) continue;
    members.clear();
    bool kept = false;
    comp[s] = 1;
    stack.push_back(s);
    while (!stack.empty()) {
      const Idx i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int c = static_cast<int>(i % W), r = static_cast<int>(i / W);
      if (r == 0 || c == 0 || r == H - 1 || c == W - 1) kept = true;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= W || rr >= H) continue;
          const Idx j = idx(cc, rr);
          if (outer[j]) kept = true;
          else if (!g.blocked[j] && comp[j] < 0) comp[j] = 1, stack.push_back(j);
        }
    }
    if (kept) out.free_cells += static_cast<long>(members.size());
    else {
      out.pockets_filled += static_cast<long>(members.size());
      for (Idx i : members) solid[i] = 1;
    }
  }
  if (out.free_cells == 0) throw std::invalid_argument("the map has no free cell");

  // Class 1: edge walls; class 2: obstacles inside. Cut columns make every piece simple.
  std::vector<int> cls(N, 0);
  for (Idx i = 0; i < N; ++i) cls[i] = outer[i] ? 1 : (solid[i] ? 2 : 0);
  std::vector<std::vector<char>> cuts(3, std::vector<char>(static_cast<size_t>(W) + 1, 0));
  for (int j = 1; j < H; ++j)
    for (int i = 1; i < W; ++i)
      for (int k = 1; k <= 2; ++k)
        if (pinch_at(i, j, [&](int c, int r) { return cls[idx(c, r)] == k; })) cuts[static_cast<size_t>(k)][static_cast<size_t>(i)] = 1;

  // The rest (free cells and inner obstacles): one simple region gives the boundary.
  std::vector<int> rest(N, -1);
  long rest_cells = 0;
  for (Idx i = 0; i < N; ++i)
    if (!outer[i]) rest[i] = 0, ++rest_cells;
  bool one_region = true;
  {
    std::vector<char> seen(N, 0);
    Idx s = 0;
    while (s < N && rest[s] < 0) ++s;
    long reached = 0;
    seen[s] = 1;
    stack.push_back(s);
    while (!stack.empty()) {
      const Idx i = stack.back();
      stack.pop_back();
      ++reached;
      const int c = static_cast<int>(i % W), r = static_cast<int>(i / W);
      const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& q : nb)
        if (q[0] >= 0 && q[1] >= 0 && q[0] < W && q[1] < H && rest[idx(q[0], q[1])] == 0 && !seen[idx(q[0], q[1])])
          seen[idx(q[0], q[1])] = 1, stack.push_back(idx(q[0], q[1]));
    }
    one_region = reached == rest_cells;
    for (int j = 1; j < H && one_region; ++j)
      for (int i = 1; i < W && one_region; ++i)
        if (pinch_at(i, j, [&](int c, int r) { return rest[idx(c, r)] == 0; })) one_region = false;
  }
  const Tracer tracer(g);
  if (one_region) {
    out.boundary = tracer.outlines(rest, 1)[0];
    for (Idx i = 0; i < N; ++i)
      if (cls[i] == 1) cls[i] = 0;  // part of the boundary now
  } else {
    out.boundary_is_rectangle = true;
    out.boundary = {g.point(0, 0), g.point(W, 0), g.point(W, H), g.point(0, H)};
    // An edge wall enclosing free space (a hole, which no simple polygon has) is cut at the
    // hole's leftmost column: no piece then surrounds it.
    std::vector<int> hole(N, -1);
    for (Idx s = 0; s < N; ++s) {
      if (outer[s] || hole[s] >= 0) continue;
      bool touches_edge = false;
      int minc = W;
      hole[s] = 1;
      stack.push_back(s);
      while (!stack.empty()) {
        const Idx i = stack.back();
        stack.pop_back();
        const int c = static_cast<int>(i % W), r = static_cast<int>(i / W);
        minc = std::min(minc, c);
        if (r == 0 || c == 0 || r == H - 1 || c == W - 1) touches_edge = true;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int cc = c + dc, rr = r + dr;
            if (cc < 0 || rr < 0 || cc >= W || rr >= H) continue;
            const Idx j = idx(cc, rr);
            if (!outer[j] && hole[j] < 0) hole[j] = 1, stack.push_back(j);
          }
      }
      if (!touches_edge && minc > 0) cuts[1][static_cast<size_t>(minc)] = 1;
    }
  }
  std::vector<int> piece;
  const int n = label_pieces(W, H, cls, cuts, piece);
  // Pieces in scan order (bottom row first), so output order is stable.
  for (auto& ring : tracer.outlines(piece, n))
    if (!ring.empty()) out.obstacles.push_back(std::move(ring));
  return out;
}

long remove_specks(Grid& g, double min_area_m2) {
  if (!(min_area_m2 > 0)) return 0;
  const int W = g.width, H = g.height;
  const Idx N = static_cast<Idx>(W) * H;
  const double cell_area = g.cell_size * g.cell_size;
  std::vector<char> seen(N, 0);
  std::vector<Idx> stack, members;
  long changed = 0;
  for (Idx s = 0; s < N; ++s) {
    if (!g.blocked[s] || seen[s]) continue;
    members.clear();
    seen[s] = 1;
    stack.push_back(s);
    while (!stack.empty()) {
      const Idx i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int c = static_cast<int>(i % W), r = static_cast<int>(i / W);
      const int nb[4][2] = {{c - 1, r}, {c + 1, r}, {c, r - 1}, {c, r + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= W || q[1] >= H) continue;
        const Idx j = static_cast<Idx>(q[1]) * W + q[0];
        if (g.blocked[j] && !seen[j]) seen[j] = 1, stack.push_back(j);
      }
    }
    if (static_cast<double>(members.size()) * cell_area < min_area_m2) {
      for (Idx i : members) g.blocked[i] = 0;
      changed += static_cast<long>(members.size());
    }
  }
  return changed;
}

long close_gaps(Grid& g, double width_m) {
  if (!(width_m > 0)) return 0;
  const int k = static_cast<int>(std::floor(width_m / (2 * g.cell_size) + 1e-9));
  if (k <= 0) return 0;
  const int W = g.width, H = g.height;
  // Separable square max (dilate) then min (erode); the map's edge repeats its last cell.
  auto filter = [&](const std::vector<std::uint8_t>& in, bool max) {
    std::vector<std::uint8_t> tmp(in.size()), out(in.size());
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) {
        std::uint8_t v = max ? 0 : 1;
        for (int d = -k; d <= k; ++d) {
          const std::uint8_t x = in[static_cast<Idx>(r) * W + std::clamp(c + d, 0, W - 1)];
          v = max ? std::max(v, x) : std::min(v, x);
        }
        tmp[static_cast<Idx>(r) * W + c] = v;
      }
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) {
        std::uint8_t v = max ? 0 : 1;
        for (int d = -k; d <= k; ++d) {
          const std::uint8_t x = tmp[static_cast<Idx>(std::clamp(r + d, 0, H - 1)) * W + c];
          v = max ? std::max(v, x) : std::min(v, x);
        }
        out[static_cast<Idx>(r) * W + c] = v;
      }
    return out;
  };
  const auto closed = filter(filter(g.blocked, true), false);
  long changed = 0;
  for (size_t i = 0; i < closed.size(); ++i) changed += closed[i] != g.blocked[i];
  g.blocked = closed;
  return changed;
}

}  // namespace deixis::mapimport
