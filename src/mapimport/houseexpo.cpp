// HouseExpo floor plans (Li et al. 2019, https://github.com/TeaganLi/HouseExpo): one JSON per house.
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/geometry/polygon.hpp"
#include "deixis/mapimport/import.hpp"
#include "text.hpp"
#include "deixis/world/world.hpp"

namespace deixis::mapimport {
namespace {

using nlohmann::json;

// nlohmann keeps no positions: a value's problem is located at its key's first occurrence.
std::pair<int, int> key_pos(const std::string& text, const std::string& key) {
  const size_t at = text.find("\"" + key + "\"");
  return at == std::string::npos ? std::pair<int, int>{1, 1} : line_col(text, at);
}

double number(const json& v, const std::string& file, std::pair<int, int> pos, const std::string& what) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    fail(file, pos.first, pos.second, fmt::format("{} must be a finite number, got {}", what, v.dump()));
  return v.get<double>();
}

// Drops repeated and collinear vertices (and a closing repeat of the first).
geo::Ring clean_ring(geo::Ring r) {
  geo::Ring a;
  for (const auto& p : r)
    if (a.empty() || (p - a.back()).norm() > 1e-9) a.push_back(p);
  while (a.size() > 1 && (a.front() - a.back()).norm() <= 1e-9) a.pop_back();
  bool changed = true;
  while (changed && a.size() > 3) {
    changed = false;
    for (size_t i = 0; i < a.size() && a.size() > 3; ++i) {
      const auto& p = a[(i + a.size() - 1) % a.size()];
      const auto& q = a[(i + 1) % a.size()];
      const geo::Vec2 u = a[i] - p, v = q - a[i];
      if (std::abs(geo::cross(u.x(), u.y(), v.x(), v.y())) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0) {
        a.erase(a.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
  return a;
}

}  // namespace

Imported import_houseexpo(const std::string& path, const HouseExpoOptions& opt) {
  const std::string text = read_bytes(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [l, c] = line_col(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    if (const auto p = what.find("parse error"); p != std::string::npos) what = what.substr(p);
    fail(path, l, c, fmt::format("not valid JSON: {}", what));
  }
  if (!j.is_object()) fail(path, 1, 1, "a HouseExpo file is a JSON object with verts, room_category and bbox");
  if (!j.contains("verts")) fail(path, 1, 1, "no 'verts' (the house's outline, a list of [x, y] in metres)");
  const auto vpos = key_pos(text, "verts");
  const json& verts = j["verts"];
  if (!verts.is_array()) fail(path, vpos.first, vpos.second, "'verts' must be a list of [x, y] points");
  geo::Ring outline;
  for (size_t i = 0; i < verts.size(); ++i) {
    const json& p = verts[i];
    if (!p.is_array() || p.size() != 2)
      fail(path, vpos.first, vpos.second, fmt::format("verts[{}] must be a point [x, y], got {}", i, p.dump()));
    outline.emplace_back(number(p[0], path, vpos, fmt::format("verts[{}][0]", i)),
                         number(p[1], path, vpos, fmt::format("verts[{}][1]", i)));
  }
  outline = clean_ring(outline);
  if (outline.size() < 3) fail(path, vpos.first, vpos.second, "'verts' needs at least 3 distinct points");
  if (!geo::is_simple(outline))
    fail(path, vpos.first, vpos.second, "'verts' is not a simple polygon (its edges cross)");

  Imported im;
  im.env.name = stem_name(path);
  if (j.contains("id") && j["id"].is_string()) im.env.description = "HouseExpo house " + j["id"].get<std::string>();
  im.env.boundary = outline;
  im.notes.push_back(fmt::format("Imported from the HouseExpo floor plan {}: the boundary is 'verts' ({} vertices after "
                                 "dropping repeated and collinear ones), metres as in the file.",
                                 path, outline.size()));
  if (!j.contains("room_category")) return im;
  const auto rpos = key_pos(text, "room_category");
  const json& rooms = j["room_category"];
  if (!rooms.is_object())
    fail(path, rpos.first, rpos.second, "'room_category' must map a category to a list of boxes [xmin, ymin, xmax, ymax]");
  const world::World w(im.env);
  int dropped = 0, n_rooms = 0;
  for (const auto& [cat, boxes_in] : rooms.items()) {
    json boxes = boxes_in;
    if (boxes.is_array() && !boxes.empty() && boxes[0].is_number()) boxes = json::array({boxes_in});  // one bare box
    if (!boxes.is_array())
      fail(path, rpos.first, rpos.second, fmt::format("room_category.{} must be a list of boxes", cat));
    std::string base;
    for (char c : cat) base += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    if (base.empty() || !std::isalpha(static_cast<unsigned char>(base[0]))) base = "room_" + base;
    for (size_t k = 0; k < boxes.size(); ++k) {
      const json& b = boxes[k];
      const auto where = fmt::format("room_category.{}[{}]", cat, k);
      if (!b.is_array() || b.size() != 4)
        fail(path, rpos.first, rpos.second, fmt::format("{} must be a box [xmin, ymin, xmax, ymax], got {}", where, b.dump()));
      double x0 = number(b[0], path, rpos, where), y0 = number(b[1], path, rpos, where);
      double x1 = number(b[2], path, rpos, where), y1 = number(b[3], path, rpos, where);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      ++n_rooms;
      const std::string id = fmt::format("{}_{}", base, k + 1);
      // The box's centre if it has room, else the point of a 21 x 21 lattice in the box farthest from walls.
      geo::Vec2 best((x0 + x1) / 2, (y0 + y1) / 2);
      double best_d = w.in_free_space(best, 0) ? w.walls().nearest_distance(best.x(), best.y()) : -1;
      if (best_d < opt.clearance_m)
        for (int a = 0; a <= 20; ++a)
          for (int c = 0; c <= 20; ++c) {
            const geo::Vec2 p(x0 + (x1 - x0) * a / 20.0, y0 + (y1 - y0) * c / 20.0);
            if (!w.in_free_space(p, 0)) continue;
            const double d = w.walls().nearest_distance(p.x(), p.y());
            if (d > best_d + 1e-12) best_d = d, best = p;
          }
      if (best_d < opt.clearance_m) {
        ++dropped;
        im.notes.push_back(fmt::format("Room {} ({} box [{}, {}, {}, {}]) dropped: no point {} m clear of the walls.",
                                       id, cat, x0, y0, x1, y1, opt.clearance_m));
        continue;
      }
      im.env.starts.push_back({id, best, 0.0});
      im.env.goals.push_back({id, best, opt.goal_radius_m});
    }
  }
  im.has_starts_goals = true;
  im.notes.push_back(fmt::format("Rooms: {} of {} give a start and a goal named <category>_<n> at the room box's centre "
                                 "(or its point farthest from the walls), {} m clear.",
                                 n_rooms - dropped, n_rooms, opt.clearance_m));
  return im;
}

}  // namespace deixis::mapimport
