// The five families' layouts. Office, home and maze are drawn on a 0.1 m
// grid and converted by the importer's exact cell-edge polygons (so every
// file is simple and valid by construction); warehouse and rocks are
// polygons directly.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/error.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/common/rng.hpp"
#include "deixis/generate/generate.hpp"
#include "deixis/mapimport/import.hpp"
#include "deixis/mapimport/landmarks.hpp"
#include "deixis/world/world.hpp"

namespace deixis::generate {

namespace {

using geo::Vec2;
using mapimport::Grid;

constexpr double kCell = 0.1;        // m: the grid families' lattice
constexpr double kClearance = 0.4;   // m: starts and goals keep this far from walls (docs/environment-format.md)
constexpr double kPi = std::numbers::pi;

// Our own conversions from the raw generator output (never std distributions).
struct Random {
  Rng rng;
  explicit Random(std::uint64_t seed) : rng(seed) {}
  double real(double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }
  // Uniform in [lo, hi] by multiply-shift of 64 raw bits (bias below 2^-40 for these spans).
  int integer(int lo, int hi) {
    if (hi <= lo) return lo;
    const auto span = static_cast<unsigned __int128>(static_cast<std::uint64_t>(hi - lo) + 1);
    return lo + static_cast<int>((static_cast<unsigned __int128>(rng.next_u64()) * span) >> 64);
  }
  bool chance(double p) { return rng.uniform() < p; }
  // Fisher-Yates with integer(): a permutation of 0..n-1.
  std::vector<int> permutation(int n) {
    std::vector<int> v(static_cast<size_t>(n));
    std::iota(v.begin(), v.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(v[static_cast<size_t>(i)], v[static_cast<size_t>(integer(0, i))]);
    return v;
  }
};

int cells(double m) { return static_cast<int>(std::lround(m / kCell)); }
double at(int c) { return c * kCell; }  // the lattice coordinate of a cell edge, as Grid::point computes it

// A grid that starts solid; rooms are carved out of it.
struct Canvas {
  Grid g;
  Canvas(int w, int h) {
    g.width = w, g.height = h, g.cell_size = kCell;
    g.blocked.assign(static_cast<size_t>(w) * h, 1);
  }
  void carve(int x0, int y0, int x1, int y1) {  // [x0, x1) x [y0, y1) free
    for (int y = std::max(0, y0); y < std::min(g.height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(g.width, x1); ++x) g.set(x, y, false);
  }
  bool solid(int x, int y) const { return x < 0 || y < 0 || x >= g.width || y >= g.height || g.at(x, y); }
};

struct Rect {
  int x0, y0, x1, y1;  // cells, [x0, x1) x [y0, y1)
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  Vec2 centre() const { return {at(x0 + x1) / 2, at(y0 + y1) / 2}; }
};

world::Landmark mark(std::string id, std::string label, Vec2 p, double facing_deg) {
  world::Landmark l;
  l.id = std::move(id);
  l.label = std::move(label);
  l.at = p;
  l.facing = deg2rad(facing_deg);
  return l;
}

// `n` of the indices 0..count-1 (all when n <= 0 or n >= count), in increasing order.
std::vector<int> choose(Random& r, int count, int n) {
  auto p = r.permutation(count);
  if (n > 0 && n < count) p.resize(static_cast<size_t>(n));
  std::sort(p.begin(), p.end());
  return p;
}

void keep_pairs(Random& r, world::Environment& env, int pairs) {
  auto pick = [&](auto& v) {
    const auto idx = choose(r, static_cast<int>(v.size()), pairs);
    std::remove_reference_t<decltype(v)> out;
    for (int i : idx) out.push_back(v[static_cast<size_t>(i)]);
    v = std::move(out);
  };
  pick(env.starts);
  pick(env.goals);
}

void grid_walls(const Canvas& c, Generated& out) {
  auto im = mapimport::environment_from_grid(c.g, out.env.name);
  out.env.boundary = std::move(im.env.boundary);
  out.env.obstacles = std::move(im.env.obstacles);
}

void add_jambs(Generated& out) {
  mapimport::LandmarkOptions o;
  o.corners = false, o.signs = false;
  for (auto l : mapimport::auto_landmarks(out.env, o)) out.env.landmarks.push_back(std::move(l));
}

// ---------------------------------------------------------------- office
void office(Random& r, const Params& p, Generated& out) {
  const int w = cells(p.at("wall_m")), C = cells(p.at("corridor_width_m")), D = cells(p.at("room_depth_m"));
  const int dw = cells(p.at("door_width_m"));
  const int n = static_cast<int>(p.at("rooms_per_side")), sides = static_cast<int>(p.at("sides"));
  const int posters = static_cast<int>(p.at("posters_per_room"));
  const int min_w = std::max(cells(2.5), dw + 10);
  auto widths = [&] {
    std::vector<int> v;
    for (int i = 0; i < n; ++i)
      v.push_back(std::max(min_w, cells(p.at("room_width_m") + r.real(-p.at("room_jitter_m"), p.at("room_jitter_m")))));
    return v;
  };
  std::vector<std::vector<int>> side_w = {widths()};
  auto total = [&](const std::vector<int>& v) { return std::accumulate(v.begin(), v.end(), 0) + (n - 1) * w; };
  const int L = total(side_w[0]);
  if (sides == 2) {
    auto v = widths();
    v.back() += L - total(v);  // both sides end together
    if (v.back() < min_w) v = side_w[0];
    side_w.push_back(v);
  }
  const int H = sides == 2 ? 2 * D + C + 4 * w : D + C + 3 * w;
  Canvas cv(L + 2 * w, H);
  const int cy0 = w + D + w, cy1 = cy0 + C;  // corridor
  cv.carve(w, cy0, w + L, cy1);
  int k = 0;
  for (int s = 0; s < sides; ++s) {
    const bool south = s == 0;
    const int ry0 = south ? w : cy1 + w, ry1 = ry0 + D;
    const int wall0 = south ? ry1 : cy1, wall1 = wall0 + w;  // between room and corridor
    int x = w;
    for (int i = 0; i < n; ++i) {
      const int rw = side_w[static_cast<size_t>(s)][static_cast<size_t>(i)];
      const Rect room{x, ry0, x + rw, ry1};
      ++k;
      cv.carve(room.x0, room.y0, room.x1, room.y1);
      const int xd = r.integer(x + 5, x + rw - dw - 5);
      cv.carve(xd, wall0, xd + dw, wall1);
      const double into_corridor = south ? 90 : 270, into_room = south ? 270 : 90;
      const double corridor_face = at(south ? wall1 : wall0), room_face = at(south ? wall0 : wall1);
      out.env.landmarks.push_back(mark(fmt::format("door_sign_{}", k), fmt::format("Room {} door sign", k),
                                       {at(xd + dw + 3), corridor_face}, into_corridor));
      out.env.landmarks.push_back(mark(fmt::format("door_inside_{}", k), fmt::format("Room {} door, inside", k),
                                       {at(xd - 3), room_face}, into_room));
      world::Start st{fmt::format("room_{}", k), room.centre(), deg2rad(into_corridor)};
      out.env.starts.push_back(st);
      if (posters >= 1) {
        const Vec2 pp(at(r.integer(x + 6, x + rw - 6)), at(south ? ry0 : ry1));
        out.env.landmarks.push_back(mark(fmt::format("poster_{}", k), fmt::format("Room {} poster", k), pp, into_corridor));
        out.env.goals.push_back({fmt::format("poster_{}", k), pp + Vec2(0, south ? 1.0 : -1.0), 0.9});
      } else {
        out.env.goals.push_back({fmt::format("room_{}", k), room.centre(), 0.9});
      }
      if (posters >= 2) {
        const bool west = r.chance(0.5);
        const Vec2 pp(at(west ? x : x + rw), at(r.integer(ry0 + 6, ry1 - 6)));
        out.env.landmarks.push_back(
            mark(fmt::format("poster_{}b", k), fmt::format("Room {} side poster", k), pp, west ? 0 : 180));
      }
      x += rw + w;
    }
  }
  const double cmid = at(cy0 + cy1) / 2;
  out.env.landmarks.push_back(mark("corridor_west_sign", "Corridor west end sign", {at(w), cmid}, 0));
  out.env.landmarks.push_back(mark("corridor_east_sign", "Corridor east end sign", {at(w + L), cmid}, 180));
  out.env.starts.push_back({"corridor_west", {at(w) + 1.0, cmid}, 0.0});
  grid_walls(cv, out);
  if (p.at("door_jambs") > 0) add_jambs(out);
  keep_pairs(r, out.env, static_cast<int>(p.at("pairs")));
  out.env.description = fmt::format("Office floor: {} rooms on {} side(s) of a {} m corridor, {} m long.", k, sides,
                                    p.at("corridor_width_m"), at(L));
  out.notes.push_back(fmt::format("Office floor {:.1f} x {:.1f} m: {} rooms ({} m deep) on {} side(s) of a {} m "
                                  "corridor, {} m doors, {} m walls; starts room_<k> at room centres, goals "
                                  "poster_<k> 1 m in front of each room's poster.",
                                  at(L + 2 * w), at(H), k, p.at("room_depth_m"), sides, p.at("corridor_width_m"),
                                  p.at("door_width_m"), p.at("wall_m")));
}

// ---------------------------------------------------------------- home
// Long (about 115 lines): split, doors, names, posters and goals share the room list and the canvas.
void home(Random& r, const Params& p, Generated& out) {
  const int W = cells(p.at("width_m")), H = cells(p.at("depth_m")), w = cells(p.at("wall_m"));
  const int dw = cells(p.at("door_width_m")), minr = cells(p.at("min_room_m"));
  const int want = static_cast<int>(p.at("rooms"));
  std::vector<Rect> rooms = {{w, w, W - w, H - w}};
  while (static_cast<int>(rooms.size()) < want) {
    // Split the largest room that can be split, across its longer side.
    int best = -1;
    for (size_t i = 0; i < rooms.size(); ++i) {
      const auto& q = rooms[i];
      if (std::max(q.w(), q.h()) < 2 * minr + w) continue;
      if (best < 0 || q.w() * q.h() > rooms[static_cast<size_t>(best)].w() * rooms[static_cast<size_t>(best)].h())
        best = static_cast<int>(i);
    }
    if (best < 0) break;
    Rect q = rooms[static_cast<size_t>(best)];
    const bool vertical = q.w() >= q.h();  // a wall running north-south
    const int len = vertical ? q.w() : q.h();
    const int lo = (vertical ? q.x0 : q.y0) + minr, hi = (vertical ? q.x0 : q.y0) + len - minr - w;
    const int cut = r.integer(lo, hi);
    Rect a = q, b = q;
    if (vertical) a.x1 = cut, b.x0 = cut + w;
    else a.y1 = cut, b.y0 = cut + w;
    rooms[static_cast<size_t>(best)] = a;
    rooms.push_back(b);
  }
  Canvas cv(W, H);
  for (const auto& q : rooms) cv.carve(q.x0, q.y0, q.x1, q.y1);
  // Doors: between rooms whose facing walls overlap enough, a random spanning tree first.
  struct Edge {
    int a, b;
    bool vertical;  // the wall runs north-south (rooms side by side in x)
    int pos, lo, hi;  // wall cell x (vertical) or y; the door's range along the wall
  };
  std::vector<Edge> edges;
  for (int i = 0; i < static_cast<int>(rooms.size()); ++i)
    for (int j = 0; j < static_cast<int>(rooms.size()); ++j) {
      const auto &a = rooms[static_cast<size_t>(i)], &b = rooms[static_cast<size_t>(j)];
      if (a.x1 + w == b.x0) {
        const int lo = std::max(a.y0, b.y0) + 4, hi = std::min(a.y1, b.y1) - 4 - dw;
        if (hi >= lo) edges.push_back({i, j, true, a.x1, lo, hi});
      }
      if (a.y1 + w == b.y0) {
        const int lo = std::max(a.x0, b.x0) + 4, hi = std::min(a.x1, b.x1) - 4 - dw;
        if (hi >= lo) edges.push_back({i, j, false, a.y1, lo, hi});
      }
    }
  std::vector<int> parent(rooms.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  int doors = 0;
  for (int e : r.permutation(static_cast<int>(edges.size()))) {
    const auto& d = edges[static_cast<size_t>(e)];
    const bool tree = root(d.a) != root(d.b);
    if (!tree && !r.chance(p.at("extra_doors"))) continue;
    parent[static_cast<size_t>(root(d.a))] = root(d.b);
    const int s = r.integer(d.lo, d.hi);
    if (d.vertical) cv.carve(d.pos, s, d.pos + w, s + dw);
    else cv.carve(s, d.pos, s + dw, d.pos + w);
    ++doors;
  }
  for (size_t i = 1; i < rooms.size(); ++i)
    if (root(static_cast<int>(i)) != root(0))
      out.notes.push_back(fmt::format("Room {} has no door wide enough: it is closed.", i + 1));
  // Names by size: the largest is the living room, then the kitchen, the smallest the bath.
  std::vector<int> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rooms[static_cast<size_t>(a)].w() * rooms[static_cast<size_t>(a)].h() >
           rooms[static_cast<size_t>(b)].w() * rooms[static_cast<size_t>(b)].h();
  });
  std::vector<std::string> names(rooms.size());
  int bed = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    std::string& nm = names[static_cast<size_t>(order[k])];
    if (k == 0) nm = "living";
    else if (k == 1) nm = "kitchen";
    else if (k + 1 == order.size() && order.size() >= 3) nm = "bath";
    else nm = fmt::format("bedroom_{}", ++bed);
  }
  for (size_t i = 0; i < rooms.size(); ++i) {
    const Rect& q = rooms[i];
    out.env.starts.push_back({names[i], q.centre(), 0.0});
    // A poster on a wall of the room (behind it solid, not a doorway), facing in.
    bool placed = false;
    for (int t = 0; t < 20 && !placed; ++t) {
      const int side = r.integer(0, 3);  // 0 south, 1 north, 2 west, 3 east
      const bool horiz = side < 2;
      const int len = horiz ? q.w() : q.h();
      if (len < 12) continue;
      const int s = (horiz ? q.x0 : q.y0) + r.integer(6, len - 6);
      const int face = side == 0 ? q.y0 : side == 1 ? q.y1 : side == 2 ? q.x0 : q.x1;
      const int behind = side == 0 || side == 2 ? face - 1 : face;  // the wall cell just outside the room
      if (horiz ? !(cv.solid(s, behind) && cv.solid(s - 3, behind) && cv.solid(s + 3, behind))
                : !(cv.solid(behind, s) && cv.solid(behind, s - 3) && cv.solid(behind, s + 3)))
        continue;
      const double facing = side == 0 ? 90 : side == 1 ? 270 : side == 2 ? 0 : 180;
      const Vec2 pp = horiz ? Vec2(at(s), at(face)) : Vec2(at(face), at(s));
      const int depth = horiz ? q.h() : q.w();
      out.env.landmarks.push_back(mark(fmt::format("poster_{}", names[i]), fmt::format("Poster in the {}", names[i]), pp, facing));
      const Vec2 dir(std::cos(deg2rad(facing)), std::sin(deg2rad(facing)));
      out.env.goals.push_back({names[i], depth >= cells(2.2) ? Vec2(pp + dir * 1.0) : q.centre(), 0.9});
      placed = true;
    }
    if (!placed) out.env.goals.push_back({names[i], q.centre(), 0.9});
  }
  grid_walls(cv, out);
  if (p.at("door_jambs") > 0) add_jambs(out);
  keep_pairs(r, out.env, static_cast<int>(p.at("pairs")));
  out.env.description = fmt::format("Home of {} rooms, {} x {} m.", rooms.size(), at(W), at(H));
  out.notes.push_back(fmt::format("Home {} x {} m, {} rooms (split at random, none under {} m), {} doors of {} m; "
                                  "starts at room centres, goals 1 m in front of each room's poster, both named by room.",
                                  at(W), at(H), rooms.size(), p.at("min_room_m"), doors, p.at("door_width_m")));
}

// ---------------------------------------------------------------- maze
// Long (about 80 lines): the maze's steps in order (carve a spanning tree,
// open the extra loops, draw walls on the canvas, name dead ends, place the
// signs, starts and goals), sharing the cell grid.
void maze(Random& r, const Params& p, Generated& out) {
  const int R = static_cast<int>(p.at("rows")), C = static_cast<int>(p.at("cols"));
  const int s = cells(p.at("cell_m")), w = cells(p.at("wall_m"));
  Canvas cv(C * (s + w) + w, R * (s + w) + w);
  auto x0 = [&](int c) { return w + c * (s + w); };
  auto y0 = [&](int rr) { return w + rr * (s + w); };
  for (int rr = 0; rr < R; ++rr)
    for (int c = 0; c < C; ++c) cv.carve(x0(c), y0(rr), x0(c) + s, y0(rr) + s);
  // open[cell][dir]: 0 east, 1 north, 2 west, 3 south
  std::vector<std::array<bool, 4>> open(static_cast<size_t>(R * C), {false, false, false, false});
  const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
  auto id = [&](int rr, int c) { return static_cast<size_t>(rr * C + c); };
  auto knock = [&](int rr, int c, int d) {
    open[id(rr, c)][static_cast<size_t>(d)] = true;
    open[id(rr + dy[d], c + dx[d])][static_cast<size_t>((d + 2) % 4)] = true;
    if (d == 0) cv.carve(x0(c) + s, y0(rr), x0(c) + s + w, y0(rr) + s);
    if (d == 1) cv.carve(x0(c), y0(rr) + s, x0(c) + s, y0(rr) + s + w);
    if (d == 2) cv.carve(x0(c) - w, y0(rr), x0(c), y0(rr) + s);
    if (d == 3) cv.carve(x0(c), y0(rr) - w, x0(c) + s, y0(rr));
  };
  std::vector<bool> seen(static_cast<size_t>(R * C), false);
  std::vector<std::pair<int, int>> stack = {{r.integer(0, R - 1), r.integer(0, C - 1)}};
  seen[id(stack[0].first, stack[0].second)] = true;
  while (!stack.empty()) {
    const auto [rr, c] = stack.back();
    int nb[4], m = 0;
    for (int d = 0; d < 4; ++d) {
      const int r2 = rr + dy[d], c2 = c + dx[d];
      if (r2 >= 0 && r2 < R && c2 >= 0 && c2 < C && !seen[id(r2, c2)]) nb[m++] = d;
    }
    if (m == 0) {
      stack.pop_back();
      continue;
    }
    const int d = nb[r.integer(0, m - 1)];
    knock(rr, c, d);
    seen[id(rr + dy[d], c + dx[d])] = true;
    stack.push_back({rr + dy[d], c + dx[d]});
  }
  int loops = 0;
  for (int rr = 0; rr < R; ++rr)
    for (int c = 0; c < C; ++c)
      for (int d = 0; d < 2; ++d) {  // east and north walls inside the maze
        if (rr + dy[d] >= R || c + dx[d] >= C || open[id(rr, c)][static_cast<size_t>(d)]) continue;
        if (r.chance(p.at("loops"))) knock(rr, c, d), ++loops;
      }
  for (int rr = 0; rr < R; ++rr)
    for (int c = 0; c < C; ++c) {
      const auto& o = open[id(rr, c)];
      const int exits = o[0] + o[1] + o[2] + o[3];
      const Vec2 centre(at(2 * x0(c) + s) / 2, at(2 * y0(rr) + s) / 2);
      int toward = 0;
      for (int d = 0; d < 4; ++d)
        if (o[static_cast<size_t>(d)]) toward = d;
      out.env.starts.push_back({fmt::format("cell_{}_{}", rr, c), centre, deg2rad(90.0 * toward)});
      out.env.goals.push_back({fmt::format("cell_{}_{}", rr, c), centre, std::min(0.75, p.at("cell_m") / 2)});
      if (exits != 1) continue;
      // The dead end's back wall, facing its opening.
      const int back = (toward + 2) % 4;
      const Vec2 half(at(s) / 2 * dx[back], at(s) / 2 * dy[back]);
      out.env.landmarks.push_back(mark(fmt::format("dead_end_{}_{}", rr, c), fmt::format("Dead end sign ({}, {})", rr, c),
                                       centre + half, 90.0 * toward));
    }
  grid_walls(cv, out);
  if (p.at("corner_landmarks") > 0) {
    mapimport::LandmarkOptions o;
    o.doors = false, o.signs = false;
    o.min_separation_m = p.at("corner_separation_m");
    auto extra = mapimport::auto_landmarks(out.env, o);
    // Corners keep their distance from the dead-end signs as well.
    for (auto& l : extra) {
      bool far = true;
      for (const auto& m : out.env.landmarks) far = far && (m.at - l.at).norm() >= o.min_separation_m;
      if (far) out.env.landmarks.push_back(std::move(l));
    }
  }
  keep_pairs(r, out.env, static_cast<int>(p.at("pairs")));
  out.env.description = fmt::format("Maze of {} x {} cells of {} m.", R, C, p.at("cell_m"));
  out.notes.push_back(fmt::format("Maze {} x {} cells of {} m with {} m walls (depth-first backtracker; {} extra "
                                  "openings); starts and goals cell_<row>_<col> at cell centres (row 0 south).",
                                  R, C, p.at("cell_m"), p.at("wall_m"), loops));
}

// ---------------------------------------------------------------- warehouse
world::Ring box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

void warehouse(Random& r, const Params& p, Generated& out) {
  const int C = static_cast<int>(p.at("cols")), R = static_cast<int>(p.at("rows"));
  const double rw = p.at("rack_width_m"), rl = p.at("rack_length_m"), a = p.at("aisle_m"), ca = p.at("cross_aisle_m");
  const double m = p.at("margin_m");
  const double W = 2 * m + C * rw + (C - 1) * a, H = 2 * m + R * rl + (R - 1) * ca;
  out.env.boundary = box(0, 0, W, H);
  auto cx = [&](int c) { return m + c * (rw + a); };   // west face of column c
  auto ry = [&](int rr) { return m + rr * (rl + ca); };  // south face of row rr
  int racks = 0;
  for (int c = 0; c < C; ++c)
    for (int rr = 0; rr < R; ++rr) {
      if (r.chance(p.at("missing_fraction"))) continue;
      ++racks;
      out.env.obstacles.push_back({fmt::format("rack_{}_{}", c, rr), box(cx(c), ry(rr), cx(c) + rw, ry(rr) + rl), true});
      if (c % 2 == 0 && c + 1 < C) {  // a bay label on the east face, facing the aisle
        const Vec2 lp(cx(c) + rw, ry(rr) + rl / 2);
        out.env.landmarks.push_back(mark(fmt::format("bay_{}_{}", c, rr), fmt::format("Bay label column {} row {}", c, rr), lp, 0));
        out.env.goals.push_back({fmt::format("bay_{}_{}", c, rr), lp + Vec2(a / 2, 0), 0.75});
      }
      if (rr == 0)
        out.env.landmarks.push_back(mark(fmt::format("end_{}_s", c), fmt::format("Rack column {} south end label", c),
                                         {cx(c) + rw / 2, ry(0)}, 270));
      if (rr == R - 1)
        out.env.landmarks.push_back(mark(fmt::format("end_{}_n", c), fmt::format("Rack column {} north end label", c),
                                         {cx(c) + rw / 2, ry(R - 1) + rl}, 90));
    }
  for (int k = 0; k + 1 < C; ++k) {  // two-sided signs hanging over both mouths of every aisle
    const double x = cx(k) + rw + a / 2;
    for (const bool south : {true, false}) {
      world::Landmark l;
      l.id = fmt::format("aisle_{}_{}", k + 1, south ? "s" : "n");
      l.label = fmt::format("Aisle {} sign ({} mouth)", k + 1, south ? "south" : "north");
      l.at = {x, south ? ry(0) : ry(R - 1) + rl};
      out.env.landmarks.push_back(std::move(l));
    }
  }
  const int docks = static_cast<int>(p.at("docks"));
  for (int d = 0; d < docks; ++d) {
    const double x = W * (d + 1) / (docks + 1);
    out.env.landmarks.push_back(mark(fmt::format("dock_{}", d + 1), fmt::format("Dock door {} sign", d + 1), {x, 0}, 90));
    out.env.starts.push_back({fmt::format("dock_{}", d + 1), {x, std::min(1.5, m / 2)}, deg2rad(90.0)});
  }
  out.env.landmarks.push_back(mark("exit_north", "Exit sign, north wall", {W / 2, H}, 270));
  out.env.goals.push_back({"exit_north", {W / 2, H - std::min(1.0, m / 2)}, 0.9});
  keep_pairs(r, out.env, static_cast<int>(p.at("pairs")));
  out.env.description = fmt::format("Warehouse hall {} x {} m, {} racks in {} columns.", W, H, racks, C);
  out.notes.push_back(fmt::format("Warehouse hall {} x {} m: {} of {} racks ({} x {} m) in {} columns x {} rows, {} m "
                                  "aisles, {} m cross aisles, {} m main aisles; starts at the dock doors, goals in "
                                  "aisles before the bay labels and at the north exit.",
                                  W, H, racks, C * R, rw, rl, C, R, a, ca, m));
}

// ---------------------------------------------------------------- rocks
void rocks(Random& r, const Params& p, Generated& out) {
  const double W = p.at("width_m"), H = p.at("depth_m"), gap = p.at("gap_m");
  const double rmin = p.at("rock_min_m"), rmax = p.at("rock_max_m");
  out.env.boundary = box(0, 0, W, H);
  struct Rock {
    Vec2 c;
    double r;
  };
  std::vector<Rock> placed;
  const int want = static_cast<int>(p.at("rocks"));
  for (int t = 0; t < want * 200 && static_cast<int>(placed.size()) < want; ++t) {
    const double rad = r.real(rmin, rmax);
    const double lo = rad + gap;
    if (2 * lo >= W || 2 * lo >= H) continue;
    const Vec2 c(r.real(lo, W - lo), r.real(lo, H - lo));
    bool ok = true;
    for (const auto& q : placed) ok = ok && (q.c - c).norm() >= q.r + rad + gap;
    if (!ok) continue;
    const int n = r.integer(5, 8);
    const double base = r.real(0, 2 * kPi);
    world::Ring ring;
    int tip = 0;
    double tip_r = 0;
    for (int i = 0; i < n; ++i) {
      const double ang = base + 2 * kPi * (i + r.real(-0.3, 0.3)) / n;  // increasing: a star-shaped, simple ring
      const double rr = rad * r.real(0.7, 1.0);
      if (rr > tip_r) tip_r = rr, tip = i;
      ring.push_back(c + rr * Vec2(std::cos(ang), std::sin(ang)));
    }
    placed.push_back({c, rad});
    const int k = static_cast<int>(placed.size());
    const bool low = r.chance(p.at("low_fraction"));
    out.env.obstacles.push_back({fmt::format("rock_{}", k), ring, !low});
    world::Landmark l;
    l.id = fmt::format("rock_{}", k);
    l.label = fmt::format("{} rock {}", low ? "Low" : "Tall", k);
    l.at = ring[static_cast<size_t>(tip)];
    out.env.landmarks.push_back(l);
    // A goal beside it, 1 m out from its landmark.
    const Vec2 dir = (l.at - c).normalized();
    out.env.goals.push_back({fmt::format("near_rock_{}", k), l.at + dir * 1.0, 0.9});
  }
  auto clear = [&](Vec2 q, double need) {
    if (q.x() < need || q.y() < need || q.x() > W - need || q.y() > H - need) return false;
    for (const auto& k : placed)
      if ((k.c - q).norm() < k.r + need) return false;
    return true;
  };
  std::erase_if(out.env.goals, [&](const world::Goal& g) { return !clear(g.at, kClearance); });
  const int camps = std::max(4, static_cast<int>(p.at("pairs")));
  for (int t = 0; t < 2000 && static_cast<int>(out.env.starts.size()) < camps; ++t) {
    const Vec2 q(r.real(0, W), r.real(0, H));
    if (clear(q, 0.6)) out.env.starts.push_back({fmt::format("camp_{}", out.env.starts.size() + 1), q, r.real(-kPi, kPi)});
  }
  keep_pairs(r, out.env, static_cast<int>(p.at("pairs")));
  out.env.description = fmt::format("Rock field {} x {} m, {} rocks.", W, H, placed.size());
  out.notes.push_back(fmt::format("Rock field {} x {} m: {} of {} rocks (radius {}-{} m, gaps of at least {} m; about "
                                  "{:.0f}% low); a landmark on each rock's outermost vertex, goals near_rock_<n> 1 m "
                                  "beyond it, starts camp_<n> at random clear points.",
                                  W, H, placed.size(), want, rmin, rmax, gap, 100 * p.at("low_fraction")));
}

}  // namespace

Generated generate(const std::string& family, std::uint64_t seed, const std::vector<std::pair<std::string, double>>& given) {
  const Family* f = find_family(family);
  if (!f) {
    std::string known;
    for (const auto& n : family_names()) known += (known.empty() ? "" : ", ") + n;
    throw bad_input(fmt::format("no family named '{}' (known: {})", family, known));
  }
  Generated out;
  out.family = f->name;
  out.seed = seed;
  out.version = f->version;
  out.params = resolve_params(*f, given);
  out.env.name = default_name(*f, seed, out.params);
  // The stream depends on the family, its version and the seed, not on the parameters.
  StableHasher h;
  h.add(std::string_view("deixis.generate.v1")).add(f->name).add(static_cast<std::uint64_t>(f->version)).add(seed);
  Random r(h.digest());
  if (f->name == "office") office(r, out.params, out);
  else if (f->name == "home") home(r, out.params, out);
  else if (f->name == "maze") maze(r, out.params, out);
  else if (f->name == "warehouse") warehouse(r, out.params, out);
  else rocks(r, out.params, out);
  for (auto& n : mapimport::drop_unfit(out.env, kClearance)) out.notes.push_back(std::move(n));
  out.notes.insert(out.notes.begin(), fmt::format("Identity: {}.", identity_text(out)));
  return out;
}

}  // namespace deixis::generate
