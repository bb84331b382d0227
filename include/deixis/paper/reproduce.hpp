#pragma once
// The paper, reproduced (Crisman 1993, sections 4.5-4.6): runs its simulated
// experiments with the bundled profile on the bundled fields (and on any
// extra fields of the same kind), measures each claim from the traces, and
// renders the table of paper value against measured value with the figures
// drawn as the paper draws them. `deixis reproduce` writes it to
// docs/paper-reproduction.md; tests/paper keeps every verdict true.
#include <string>
#include <utility>
#include <vector>

#include "deixis/common/series.hpp"
#include "deixis/sim/episode.hpp"

namespace deixis::paper {

// A field of the Figure 6 kind: start at the origin heading +x, target at
// (10, 7), low crates (1.4 x 1.2 m, occludes: false) beside the straight line.
struct Crate {
  double along = 5;    // m along the line from the origin to (10, 7), to the crate's nearest corner
  double offset = 0.7; // m from the line to that corner
  int side = 1;        // +1 left of the line (north-west), -1 right
};
std::string figure6_field_yaml(const std::string& name, const std::vector<Crate>& crates, bool occludes = false);
// A Figure 7 field: an open field whose target moves by `motion_yaml` (the
// environment format's `motion:` map, flow style) from `at`.
std::string moving_field_yaml(const std::string& name, double at_x, double at_y, const std::string& motion_yaml);

struct Options {
  std::string source_dir = ".";   // checkout: environments/, catalog/
  std::string robot = "catalog/robots/crisman1993.yaml";
  // Extra fields (name, YAML text) on which the Figure 6 and Figure 7 claims must hold too.
  std::vector<std::pair<std::string, std::string>> figure6_fields, figure7_fields;
  bool stability_grid = true;
  bool variants = true;  // the readings and additions table
};

struct Claim {
  std::string id;        // stable key, e.g. "fig6.arrival"
  std::string section;   // "4.5, Fig. 6"
  std::string claim;     // what the paper says
  std::string paper;     // the paper's value
  std::string measured;  // ours
  std::string tolerance; // what counts as reproduced
  std::string before;    // measured with the model before the reproduction (issue 14)
  bool holds = false;
};

struct GridRow {
  double cameras, head, base;  // 1/s
  std::string kind;            // ordered | equal | breaks order
  std::string field;
  std::string outcome;
  int head_reversals = 0, heading_reversals = 0;
  double head_tv_deg = 0, heading_tv_deg = 0, time_s = 0, path_m = 0;
};

struct Series {
  std::string name;
  std::vector<std::pair<double, double>> xy;
};
struct Figure {
  std::string id, title, x_label, y_label, svg;  // svg: self-contained drawing
};

// One reading of the paper or one of the project's additions, set the other
// way, with the numbers the claims measure (Figure 6, 4 and 7 runs, noise off).
struct Variant {
  std::string name;      // e.g. "max_accel 6 -> 2 m/s^2"
  std::string what;      // what it is: the paper's reading or our addition
  std::string outcome6;  // Figure 6 run
  double time6 = 0, mean_sum6 = 0, head_late6 = 0;  // s, deg, deg
  double verged = 0;     // deg, mean |pan| when first within 0.087 m on the run to the target (0: never)
  double closest7 = 0;   // m, closest to the moving target while it moves
  std::string outcome7;
};

struct Report {
  std::vector<Claim> claims;
  std::vector<GridRow> grid;
  std::vector<Variant> variants;
  std::vector<Figure> figures;
  std::vector<std::string> notes;
  bool all_hold() const;
};

// What `deixis reproduce` runs: the bundled fields plus two generated
// Figure 6 fields and two more target motions (docs/paper-reproduction.md).
Options default_options(const std::string& source_dir);
Report reproduce(const Options& opt);
std::string markdown(const Report& r);
std::string html(const Report& r);

// Motion measures (docs/stability.md): common/series.hpp.
using deixis::reversals;
using deixis::total_variation;

}  // namespace deixis::paper
