// The families' parameter tables and the identity of a generated environment.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "deixis/common/error.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/generate/generate.hpp"

namespace deixis::generate {

namespace {

ParamInfo real(std::string name, double def, double lo, double hi, std::string unit, std::string what) {
  return {std::move(name), def, lo, hi, false, std::move(unit), std::move(what)};
}
ParamInfo whole(std::string name, double def, double lo, double hi, std::string unit, std::string what) {
  return {std::move(name), def, lo, hi, true, std::move(unit), std::move(what)};
}

std::vector<Family> make_families() {
  const auto pairs = whole("pairs", 3, 0, 1000, "count",
                           "starts and goals kept, each chosen at random among the named places (0: all)");
  std::vector<Family> f;
  f.push_back({"office",
               "an office floor: rooms on one or both sides of a corridor, a door from each room, a sign beside each "
               "door on the corridor side and inside, a poster in each room, corridor end signs, door jambs",
               1,
               {whole("rooms_per_side", 4, 1, 30, "count", "rooms along each side of the corridor"),
                whole("sides", 2, 1, 2, "count", "sides of the corridor with rooms"),
                real("room_width_m", 4.0, 2.5, 12, "m", "mean room width along the corridor"),
                real("room_jitter_m", 1.0, 0, 3, "m", "each room's width varies by up to this much either way"),
                real("room_depth_m", 5.0, 3, 12, "m", "room depth, corridor to outer wall"),
                real("corridor_width_m", 2.0, 1.2, 5, "m", "corridor width"),
                real("door_width_m", 1.0, 0.9, 1.6, "m", "door width"),
                real("wall_m", 0.2, 0.1, 0.5, "m", "wall thickness"),
                whole("posters_per_room", 1, 0, 2, "count", "posters: on the back wall, then on a side wall"),
                whole("door_jambs", 1, 0, 1, "0/1", "add the door jambs of --landmarks auto"),
                pairs}});
  f.push_back({"home",
               "a home of a few rooms: a rectangle split at random into rooms (living, kitchen, bedrooms, bath), "
               "doors along a random spanning tree of the rooms plus a few more, a poster per room, door jambs",
               1,
               {real("width_m", 12, 6, 30, "m", "house width (x), outer wall included"),
                real("depth_m", 9, 5, 30, "m", "house depth (y), outer wall included"),
                whole("rooms", 4, 1, 12, "count", "rooms (fewer when the house is too small to split)"),
                real("min_room_m", 2.6, 2.0, 6, "m", "no room narrower than this"),
                real("door_width_m", 0.9, 0.9, 1.4, "m", "door width"),
                real("wall_m", 0.15, 0.1, 0.4, "m", "wall thickness"),
                real("extra_doors", 0.25, 0, 1, "fraction", "chance of a door between adjacent rooms beyond the tree"),
                whole("door_jambs", 1, 0, 1, "0/1", "add the door jambs of --landmarks auto"),
                pairs}});
  f.push_back({"maze",
               "a perfect maze (depth-first backtracker) on a grid of square cells, optionally with loops; a sign at "
               "every dead end facing its opening, corner landmarks",
               1,
               {whole("rows", 6, 2, 40, "count", "maze cells north-south"),
                whole("cols", 6, 2, 40, "count", "maze cells east-west"),
                real("cell_m", 2.0, 1.2, 6, "m", "corridor width (cell size between walls)"),
                real("wall_m", 0.2, 0.1, 0.5, "m", "wall thickness"),
                real("loops", 0.1, 0, 1, "fraction", "chance that a wall left by the maze is removed"),
                whole("corner_landmarks", 1, 0, 1, "0/1", "add convex wall corners as landmarks"),
                real("corner_separation_m", 1.5, 0.3, 10, "m", "corner landmarks keep this far from other landmarks"),
                pairs}});
  f.push_back({"warehouse",
               "a warehouse hall: a block of pallet racks in columns with aisles and cross aisles, main aisles round "
               "it; aisle signs at both mouths of every aisle, bay labels, rack end labels, dock signs",
               1,
               {whole("cols", 8, 1, 60, "count", "rack columns (aisles run north-south between them)"),
                whole("rows", 2, 1, 20, "count", "racks per column (cross aisles between them)"),
                real("rack_width_m", 1.2, 0.6, 3, "m", "rack footprint, x"),
                real("rack_length_m", 4.8, 1.5, 20, "m", "rack footprint, y"),
                real("aisle_m", 1.8, 1.2, 5, "m", "aisle width between columns"),
                real("cross_aisle_m", 1.8, 1.2, 5, "m", "cross-aisle width between the racks of a column"),
                real("margin_m", 6.0, 3, 20, "m", "main aisle between the rack block and the walls"),
                real("missing_fraction", 0.05, 0, 0.5, "fraction", "chance that a rack is missing"),
                whole("docks", 3, 1, 30, "count", "dock doors (signs) in the south wall"),
                pairs}});
  f.push_back({"rocks",
               "a planetary rock field: star-shaped rocks of random size (some low, not blocking the view) scattered "
               "with a minimum gap; a landmark on each rock, goals beside rocks, camps as starts",
               1,
               {real("width_m", 30, 8, 300, "m", "field width (x)"),
                real("depth_m", 20, 8, 300, "m", "field depth (y)"),
                whole("rocks", 25, 1, 2000, "count", "rocks wanted (fewer when they do not fit)"),
                real("rock_min_m", 0.4, 0.1, 5, "m", "smallest rock radius"),
                real("rock_max_m", 1.5, 0.1, 10, "m", "largest rock radius"),
                real("gap_m", 1.2, 0.6, 10, "m", "least gap between two rocks' circles, and to the walls"),
                real("low_fraction", 0.3, 0, 1, "fraction", "share of rocks lower than the cameras (occludes: false)"),
                pairs}});
  return f;
}

}  // namespace

const std::vector<Family>& families() {
  static const std::vector<Family> f = make_families();
  return f;
}

const Family* find_family(std::string_view name) {
  for (const auto& f : families())
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<std::string> family_names() {
  std::vector<std::string> out;
  for (const auto& f : families()) out.push_back(f.name);
  return out;
}

Params resolve_params(const Family& f, const std::vector<std::pair<std::string, double>>& given) {
  Params p;
  for (const auto& i : f.params) p[i.name] = i.def;
  for (const auto& [k, v] : given) {
    const std::string& key = k;  // clang 14 (the fuzz build) cannot capture a structured binding
    const auto it = std::find_if(f.params.begin(), f.params.end(), [&](const ParamInfo& i) { return i.name == key; });
    if (it == f.params.end()) {
      std::string known;
      for (const auto& i : f.params) known += (known.empty() ? "" : ", ") + i.name;
      throw bad_input(fmt::format("family {} has no parameter '{}' (known: {})", f.name, k, known));
    }
    if (!std::isfinite(v) || v < it->min || v > it->max)
      throw bad_input(fmt::format("{}.{} must be within [{}, {}] {}, got {}", f.name, k, it->min, it->max, it->unit, v));
    if (it->integer && v != std::floor(v))
      throw bad_input(fmt::format("{}.{} must be a whole number, got {}", f.name, k, v));
    p[k] = v;
  }
  if (f.name == "rocks" && p["rock_min_m"] > p["rock_max_m"])
    throw bad_input(fmt::format("rocks.rock_min_m ({}) must not exceed rocks.rock_max_m ({})", p["rock_min_m"], p["rock_max_m"]));
  return p;
}

std::string default_name(const Family& f, std::uint64_t seed, const Params& params) {
  StableHasher h;
  h.add(std::string_view("deixis.generate.params.v1"));
  bool changed = false;
  for (const auto& i : f.params) {
    const auto it = params.find(i.name);
    const double v = it == params.end() ? i.def : it->second;
    if (v != i.def) changed = true, h.add(i.name).add(v);
  }
  if (!changed) return fmt::format("{}_{}", f.name, seed);
  return fmt::format("{}_p{}_{}", f.name, hex64(h.digest()).substr(0, 8), seed);
}

std::string identity_text(const Generated& g) {
  const Family* f = find_family(g.family);
  std::string changed;
  if (f)
    for (const auto& i : f->params)
      if (g.params.at(i.name) != i.def) changed += fmt::format("{}{}={}", changed.empty() ? "" : ", ", i.name, g.params.at(i.name));
  return fmt::format("family {} (generator version {}), seed {}, {}", g.family, g.version, g.seed,
                     changed.empty() ? "default parameters" : "parameters " + changed);
}

}  // namespace deixis::generate
