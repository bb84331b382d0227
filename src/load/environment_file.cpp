#include "deixis/load/environment_file.hpp"

#include <algorithm>
#include <filesystem>
#include <tuple>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/hash.hpp"
#include "yaml_reader.hpp"

namespace deixis::load {

using namespace detail;

namespace {

std::optional<world::LandmarkMotion> read_motion(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  MapReader m(ctx, n, path);
  if (!m.ok()) return std::nullopt;
  world::LandmarkMotion mo;
  auto type = string_field(m, "type", true);
  bool ok = type.has_value();
  if (type == "polyline") {
    mo.kind = world::LandmarkMotion::Kind::polyline;
    if (auto p = m.get("path", true)) {
      ok = read_seq(ctx, *p, m.child("path"), [&](const YAML::Node& item, const std::string& ip) {
             if (auto pt = read_point(ctx, item, ip)) mo.path.push_back(*pt);
             else ok = false;
           }) && ok;
    } else ok = false;
    if (auto s = number_field(m, "speed", true)) mo.speed = *s;
    else ok = false;
  } else if (type == "spiral") {
    mo.kind = world::LandmarkMotion::Kind::spiral;
    auto c = m.get("center", true);
    auto e = m.get("end", true);
    auto cp = c ? read_point(ctx, *c, m.child("center")) : std::nullopt;
    auto ep = e ? read_point(ctx, *e, m.child("end")) : std::nullopt;
    auto d = number_field(m, "duration_s", true);
    if (cp) mo.center = *cp;
    if (ep) mo.end = *ep;
    if (d) mo.duration = *d;
    ok = ok && cp && ep && d;
    if (auto dir = m.get("direction", false)) {
      auto s = read_string(ctx, *dir, m.child("direction"));
      if (s == "cw") mo.clockwise = true;
      else if (s == "ccw") mo.clockwise = false;
      else if (s) ctx.error(*dir, m.child("direction"), fmt::format("direction must be cw or ccw, got '{}'", *s)), ok = false;
    }
  } else if (type) {
    ctx.error(*m.get("type", false), m.child("type"),
              fmt::format("unknown motion type '{}' (known: polyline, spiral)", *type));
    ok = false;
  }
  m.finish({"path", "speed", "center", "end", "duration_s", "direction"});
  if (!ok) return std::nullopt;
  return mo;
}

void read_environment(Ctx& ctx, const YAML::Node& root, world::Environment& env, const std::string& stem) {
  MapReader m(ctx, root, "$");
  env.name = string_field(m, "name", false).value_or(stem);
  env.description = string_field(m, "description", false).value_or("");
  if (auto b = m.get("boundary", true))
    if (auto r = read_ring(ctx, *b, m.child("boundary"))) env.boundary = *r;

  if (auto n = m.get("obstacles", false))
    read_seq(ctx, *n, "$.obstacles", [&](const YAML::Node& item, const std::string& p) {
      MapReader o(ctx, item, p);
      world::Obstacle ob;
      ob.id = string_field(o, "id", false).value_or(fmt::format("obstacle_{}", env.obstacles.size()));
      if (auto poly = o.get("polygon", true))
        if (auto r = read_ring(ctx, *poly, o.child("polygon"))) ob.polygon = *r;
      if (auto occ = o.get("occludes", false))
        if (auto b = read_bool(ctx, *occ, o.child("occludes"))) ob.occludes = *b;
      o.finish();
      env.obstacles.push_back(std::move(ob));
    });

  if (auto n = m.get("landmarks", false))
    read_seq(ctx, *n, "$.landmarks", [&](const YAML::Node& item, const std::string& p) {
      MapReader o(ctx, item, p);
      world::Landmark l;
      l.id = string_field(o, "id", true).value_or("");
      l.label = string_field(o, "label", false).value_or(l.id);
      if (auto at = o.get("at", true))
        if (auto pt = read_point(ctx, *at, o.child("at"))) l.at = *pt;
      if (auto f = number_field(o, "facing", false)) l.facing = wrap_pi(deg2rad(*f));
      if (auto mo = o.get("motion", false))
        if (auto mm = read_motion(ctx, *mo, o.child("motion"))) l.motion = *mm;
      o.finish();
      env.landmarks.push_back(std::move(l));
    });

  if (auto n = m.get("starts", true))
    read_seq(ctx, *n, "$.starts", [&](const YAML::Node& item, const std::string& p) {
      MapReader o(ctx, item, p);
      world::Start s;
      s.id = string_field(o, "id", true).value_or("");
      if (auto at = o.get("at", true))
        if (auto pt = read_point(ctx, *at, o.child("at"))) s.at = *pt;
      s.heading = wrap_pi(deg2rad(number_field(o, "heading", false).value_or(0.0)));
      o.finish();
      env.starts.push_back(std::move(s));
    });

  if (auto n = m.get("goals", true))
    read_seq(ctx, *n, "$.goals", [&](const YAML::Node& item, const std::string& p) {
      MapReader o(ctx, item, p);
      world::Goal g;
      g.id = string_field(o, "id", true).value_or("");
      if (auto at = o.get("at", true))
        if (auto pt = read_point(ctx, *at, o.child("at"))) g.at = *pt;
      if (auto r = number_field(o, "radius", false)) g.radius = *r;
      o.finish();
      env.goals.push_back(std::move(g));
    });
  m.finish();
}

EnvironmentCheck finish_check(Ctx& ctx, std::optional<YAML::Node> root, const std::string& stem,
                              const world::ValidationOptions& opt) {
  EnvironmentCheck out;
  if (root) {
    world::Environment env;
    read_environment(ctx, *root, env, stem);
    // Semantic problems too, except those about a part that already failed to
    // read (a half-read polygon would only produce follow-on noise).
    Diagnostics semantic;
    for (auto& d : world::validate(env, opt)) {
      bool follow_on = false;
      for (const auto& s : ctx.diagnostics())
        follow_on = follow_on || s.path.rfind(d.path, 0) == 0 ||
                    (s.path != "$" && d.path.rfind(s.path, 0) == 0);  // "$": a bad key, not a bad part
      if (!follow_on) semantic.push_back(std::move(d));
    }
    ctx.add_located(semantic);
    if (!ctx.failed()) out.env = std::move(env);
  }
  out.problems = ctx.diagnostics();
  // Report in file order, as a reader goes through the file.
  std::stable_sort(out.problems.begin(), out.problems.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
  return out;
}

}  // namespace

EnvironmentCheck check_environment_text(const std::string& text, const std::string& display_name,
                                        const world::ValidationOptions& opt) {
  Ctx ctx(display_name);
  auto root = parse_text(ctx, text);
  return finish_check(ctx, root, std::filesystem::path(display_name).stem().string(), opt);
}

EnvironmentCheck check_environment_file(const std::string& path, const world::ValidationOptions& opt) {
  Ctx ctx(path);
  auto root = parse_file(ctx, path);
  auto out = finish_check(ctx, root, std::filesystem::path(path).stem().string(), opt);
  if (out.env) {
    out.env->source_file = path;
    out.env->file_hash = file_hash_hex(path);
  }
  return out;
}

world::Environment load_environment(const std::string& path, const world::ValidationOptions& opt) {
  auto c = check_environment_file(path, opt);
  if (!c.env) throw InputError(std::move(c.problems));
  return std::move(*c.env);
}

}  // namespace deixis::load
