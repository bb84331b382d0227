#include "deixis/primitives/catalog.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "deixis/common/angles.hpp"
#include "deixis/common/error.hpp"

namespace deixis::primitives {

const Entry* Catalog::find(const std::string& name) const {
  auto it = primitives.find(name);
  return it == primitives.end() ? nullptr : &it->second;
}

const std::vector<std::string>* Catalog::find_set(const std::string& name) const {
  auto it = sets.find(name);
  return it == sets.end() ? nullptr : &it->second;
}

Catalog default_catalog() {
  Catalog c;
  for (const auto* p : registry()) c.primitives[std::string(p->name())] = {p, Params{}};
  c.sets["approach_only"] = {"approach"};
  c.sets["paper"] = {"approach", "pass_left", "pass_right"};
  std::vector<std::string> all;
  for (const auto* p : registry()) all.emplace_back(p->name());
  c.sets["full"] = all;
  return c;
}

namespace {
double* field(Params& p, const std::string& key, double& scale) {
  scale = 1.0;
  if (key == "stop_distance_m") return &p.stop_distance;
  if (key == "clearance_m") return &p.clearance;
  if (key == "overshoot_m") return &p.overshoot;
  if (key == "timeout_s") return &p.timeout;
  if (key == "tolerance_deg") {
    scale = kPi / 180.0;
    return &p.tolerance;
  }
  return nullptr;
}
}  // namespace

bool set_key(Params& p, const std::string& key, double value, std::string* error) {
  double scale;
  double* f = field(p, key, scale);
  if (!f) {
    if (error) *error = fmt::format("unknown parameter '{}'", key);
    return false;
  }
  if (!std::isfinite(value) || value < 0 || (key == "timeout_s" && value <= 0)) {
    if (error) *error = fmt::format("'{}' must be a finite number{}, got {}", key, key == "timeout_s" ? " > 0" : " >= 0", value);
    return false;
  }
  *f = value * scale;
  return true;
}

namespace {
std::pair<Entry*, std::string> split(Catalog& c, const std::string& path) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) throw bad_input(fmt::format("unknown primitive parameter 'primitives.{}'", path));
  auto it = c.primitives.find(path.substr(0, dot));
  if (it == c.primitives.end())
    throw bad_input(fmt::format("unknown primitive '{}' in 'primitives.{}'", path.substr(0, dot), path));
  const std::string key = path.substr(dot + 1);
  const auto keys = it->second.impl->keys();
  if (std::find(keys.begin(), keys.end(), key) == keys.end())
    throw bad_input(fmt::format("primitive '{}' has no parameter '{}'", it->first, key));
  return {&it->second, key};
}
}  // namespace

void set_param(Catalog& c, const std::string& path, double value) {
  auto [e, key] = split(c, path);
  std::string err;
  if (!set_key(e->params, key, value, &err)) throw bad_input(fmt::format("primitives.{}: {}", path, err));
}

double get_param(const Catalog& c, const std::string& path) {
  Catalog copy = c;
  auto [e, key] = split(copy, path);
  double scale;
  return *field(e->params, key, scale) / scale;
}

bool has_param(const Catalog& c, const std::string& path) {
  try {
    Catalog copy = c;
    split(copy, path);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace deixis::primitives
