#pragma once
// The primitive catalog (catalog/primitives.yaml): parameters per primitive
// and named primitive sets.
#include <map>
#include <string>
#include <vector>

#include "deixis/primitives/primitive.hpp"

namespace deixis::primitives {

struct Entry {
  const Primitive* impl = nullptr;
  Params params;
};

struct Catalog {
  std::map<std::string, Entry> primitives;               // by name
  std::map<std::string, std::vector<std::string>> sets;  // set name -> primitive names

  const Entry* find(const std::string& name) const;
  const std::vector<std::string>* find_set(const std::string& name) const;
};

// Every registered primitive with default parameters, and the sets
// approach_only, paper and full.
Catalog default_catalog();

// Numeric parameter by path "<primitive>.<key>", e.g. "approach.stop_distance_m".
// Throws std::invalid_argument for unknown paths or bad values.
void set_param(Catalog& c, const std::string& path, double value);
double get_param(const Catalog& c, const std::string& path);
bool has_param(const Catalog& c, const std::string& path);
// Key -> Params field with its file unit (degrees for _deg).
bool set_key(Params& p, const std::string& key, double value, std::string* error);

}  // namespace deixis::primitives
