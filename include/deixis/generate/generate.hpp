#pragma once
// Families of generated environments (docs/generate.md): office floors, homes,
// mazes, warehouses and rock fields, each a function of (family, seed,
// parameters, generator version). Plain data out (world::Environment); the
// YAML text is load::environment_yaml's job. Random numbers come from the
// project's Rng with our own integer and real conversions (no std
// distributions), seeded by StableHasher over the identity, so the same
// identity gives the same environment on every platform.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "deixis/mapimport/grid.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::generate {

// One parameter of a family; every value is a number (integers where `integer`).
struct ParamInfo {
  std::string name;
  double def = 0, min = 0, max = 0;
  bool integer = false;
  std::string unit;  // "m", "m^2", "count", "fraction", "0/1"
  std::string what;
};

struct Family {
  std::string name;
  std::string what;
  int version = 1;  // bumped whenever the same identity would give another environment
  std::vector<ParamInfo> params;
};

const std::vector<Family>& families();
const Family* find_family(std::string_view name);  // nullptr when unknown
std::vector<std::string> family_names();

using Params = std::map<std::string, double>;  // every parameter of the family, sorted by name

// Defaults, then `given` (later entries win). Throws Error(bad_input) naming
// the parameter for an unknown name, a value out of range or a fraction for an integer.
Params resolve_params(const Family& f, const std::vector<std::pair<std::string, double>>& given);

struct Generated {
  world::Environment env;          // named default_name(...); source_file and file_hash empty
  std::vector<std::string> notes;  // the header comment: identity first, then the layout
  std::string family;
  std::uint64_t seed = 0;
  int version = 0;
  Params params;                   // resolved (every parameter)
};

// The environment name for an identity: `<family>_<seed>`, with `_p<8 hex>`
// (a hash of the parameters) inserted when any parameter differs from its default.
std::string default_name(const Family& f, std::uint64_t seed, const Params& params);
// "office v1 seed 7 {corridor_width_m: 2.4}" style: the non-default parameters only.
std::string identity_text(const Generated& g);

// The file's header comment: who made it and how to make it again, then the notes.
std::vector<std::string> header_lines(const Generated& g);

// Throws Error(bad_input) for an unknown family or bad parameters.
Generated generate(const std::string& family, std::uint64_t seed,
                   const std::vector<std::pair<std::string, double>>& params = {});

// ---- other formats (so generated maps can go through the importers)

// Cells whose centre lies outside the boundary or inside an obstacle are
// blocked; the grid's lower-left corner is the boundary box's, rounded down to a cell.
mapimport::Grid rasterize(const world::Environment& env, double cell_m);
// Moving AI `.map` text (type octile; `@` blocked, `.` free; rows from the top).
std::string movingai_map_text(const mapimport::Grid& g);
// Moving AI `.scen` text: scenario k pairs start k with goal k (cycling the
// shorter list), at their cells (from the top-left); bucket 0; optimal length
// the straight line in cells. Starts or goals outside the grid are skipped.
std::string movingai_scen_text(const world::Environment& env, const mapimport::Grid& g, const std::string& map_file);
// Binary PGM (P5): free 254, blocked 0, rows from the top (as map_server saves).
std::string pgm_bytes(const mapimport::Grid& g);

// A generated environment written in a grid format and imported back, in
// memory, as `deixis import FORMAT` does with its defaults: the grid's exact
// polygons, --landmarks auto, and for movingai the scenarios of
// movingai_scen_text (start s<k>, goal g<k>), for ros sampled starts and goals
// (4 each, seed 1, 0.4 m clearance). Named `<name>_<format>`. `cell_m`: m per cell or pixel.
Generated through_format(const Generated& g, const std::string& format, double cell_m);

}  // namespace deixis::generate
