#pragma once
// The names a command line may give, for did-you-mean hints (common/names.hpp).
#include <string>
#include <vector>

#include "deixis/common/names.hpp"
#include "deixis/primitives/catalog.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::app {

inline std::vector<std::string> start_ids(const world::Environment& e) {
  std::vector<std::string> v;
  for (const auto& s : e.starts) v.push_back(s.id);
  return v;
}
inline std::vector<std::string> goal_ids(const world::Environment& e) {
  std::vector<std::string> v;
  for (const auto& g : e.goals) v.push_back(g.id);
  return v;
}
inline std::vector<std::string> landmark_ids(const world::Environment& e) {
  std::vector<std::string> v;
  for (const auto& l : e.landmarks) v.push_back(l.id);
  return v;
}
inline std::vector<std::string> set_names(const primitives::Catalog& c) {
  std::vector<std::string> v;
  for (const auto& [name, prims] : c.sets) v.push_back(name);
  return v;
}

}  // namespace deixis::app
