#pragma once
// Geometric and referential validation of an Environment. Returns every
// problem found, each with its key path (the loader adds file positions).
#include "deixis/common/diagnostic.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::world {

struct ValidationOptions {
  // Room a start or goal needs around it, m. Environment files are checked
  // with this nominal radius; an experiment re-checks with its robot's.
  double robot_radius = 0.25;
};

// Requires finite coordinates (the loader rejects NaN and inf before this).
Diagnostics validate(const Environment& env, const ValidationOptions& opt = {});

}  // namespace deixis::world
