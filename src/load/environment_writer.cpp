#include "deixis/load/environment_writer.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/angles.hpp"

namespace deixis::load {
namespace {

// A YAML double-quoted scalar: JSON's string syntax is a subset of it.
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::string num(double v) {
  double r = std::round(v * 1e9) / 1e9;
  if (r == 0) r = 0;  // no "-0"
  return fmt::format("{}", r);
}

std::string point(const geo::Vec2& p) { return fmt::format("[{}, {}]", num(p.x()), num(p.y())); }

std::string ring(const geo::Ring& r) {
  std::string s = "[";
  for (size_t i = 0; i < r.size(); ++i) s += (i ? ", " : "") + point(r[i]);
  return s + "]";
}

std::string degrees(double rad) { return num(std::round(rad2deg(rad) * 1e6) / 1e6); }

}  // namespace

std::string environment_yaml(const world::Environment& env, const std::vector<std::string>& header) {
  std::string o;
  for (const auto& h : header) {
    // A note may span lines; each becomes a comment line.
    size_t b = 0;
    while (true) {
      const size_t e = h.find('\n', b);
      o += "# " + h.substr(b, e == std::string::npos ? std::string::npos : e - b) + "\n";
      if (e == std::string::npos) break;
      b = e + 1;
    }
  }
  o += "name: " + quoted(env.name) + "\n";
  if (!env.description.empty()) o += "description: " + quoted(env.description) + "\n";
  o += "boundary:\n";
  for (const auto& p : env.boundary) o += "  - " + point(p) + "\n";
  o += env.obstacles.empty() ? "obstacles: []\n" : "obstacles:\n";
  for (const auto& ob : env.obstacles) {
    o += "  - id: " + quoted(ob.id) + "\n";
    if (!ob.occludes) o += "    occludes: false\n";
    o += "    polygon: " + ring(ob.polygon) + "\n";
  }
  o += env.landmarks.empty() ? "landmarks: []\n" : "landmarks:\n";
  for (const auto& l : env.landmarks) {
    o += "  - id: " + quoted(l.id) + "\n";
    if (l.label != l.id) o += "    label: " + quoted(l.label) + "\n";
    o += "    at: " + point(l.at) + "\n";
    if (l.facing) o += "    facing: " + degrees(*l.facing) + "\n";
    const auto& m = l.motion;
    if (m.kind == world::LandmarkMotion::Kind::polyline) {
      std::string path;
      for (size_t i = 0; i < m.path.size(); ++i) path += (i ? ", " : "") + point(m.path[i]);
      o += fmt::format("    motion: {{type: polyline, path: [{}], speed: {}}}\n", path, num(m.speed));
    } else if (m.kind == world::LandmarkMotion::Kind::spiral) {
      o += fmt::format("    motion: {{type: spiral, center: {}, end: {}, duration_s: {}, direction: {}}}\n",
                       point(m.center), point(m.end), num(m.duration), m.clockwise ? "cw" : "ccw");
    }
  }
  o += env.starts.empty() ? "starts: []\n" : "starts:\n";
  for (const auto& s : env.starts)
    o += fmt::format("  - {{id: {}, at: {}, heading: {}}}\n", quoted(s.id), point(s.at), degrees(s.heading));
  o += env.goals.empty() ? "goals: []\n" : "goals:\n";
  for (const auto& g : env.goals)
    o += fmt::format("  - {{id: {}, at: {}, radius: {}}}\n", quoted(g.id), point(g.at), num(g.radius));
  return o;
}

}  // namespace deixis::load
