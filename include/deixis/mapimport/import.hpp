#pragma once
// Importers of foreign map formats into environments (docs/import.md):
// Moving AI grid maps and scenarios, ROS map_server occupancy grids, HouseExpo
// floor plans. Each reads its own files and reports bad input as
// `FILE:LINE:COL: what is wrong` (InputError).
#include <cstdint>
#include <string>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/mapimport/grid.hpp"
#include "deixis/world/environment.hpp"

namespace deixis::mapimport {

// An environment and what its header comment should say about its making.
struct Imported {
  world::Environment env;
  std::vector<std::string> notes;  // source, conversion, dropped items: one line each
  bool has_landmarks = false;      // the source defines landmarks (none of the formats here does)
  bool has_starts_goals = false;   // the source defines starts and goals
};

// The boundary and obstacles of a grid, obstacles named obstacle_<n>; notes on the conversion.
Imported environment_from_grid(const Grid& g, const std::string& name);

// ---- Moving AI (.map, .scen)
struct MovingAiOptions {
  double cell_size_m = 1.0;
  std::string scen_path;    // "" = no scenarios
  int pairs = 0;            // scenarios kept, spread over the buckets; 0 = all
  double goal_radius_m = 0.5;
};
Grid read_movingai_map(const std::string& path, double cell_size_m);
struct Scenario {
  int k = 0;                // line number after the version line (1 = the first scenario)
  int line = 0;             // line in the file
  int bucket = 0;
  std::string map;
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;  // cells from the top-left
  double optimal_length = 0;  // cells (octile)
};
std::vector<Scenario> read_movingai_scen(const std::string& path);
// `pairs` of the scenarios, evenly spaced through them in (bucket, line) order; all when pairs <= 0.
std::vector<Scenario> spread_over_buckets(std::vector<Scenario> s, int pairs);
Imported import_movingai(const std::string& map_path, const MovingAiOptions& opt);
// The same from text already read (lines without their line ends); the paths
// name the texts in messages and notes. Scenarios are read when opt.scen_path is set.
Grid parse_movingai_map(const std::vector<std::string>& lines, const std::string& path, double cell_size_m);
std::vector<Scenario> parse_movingai_scen(const std::vector<std::string>& lines, const std::string& path);
Imported import_movingai_lines(const std::vector<std::string>& map_lines, const std::string& map_path,
                               const std::vector<std::string>& scen_lines, const MovingAiOptions& opt);

// ---- ROS map_server (YAML + PGM/PNG). The YAML is read by load::read_ros_map_yaml.
struct RosMapSpec {
  std::string yaml_file;         // for messages and the header comment
  std::string image;             // path of the image, resolved against the YAML's folder
  double resolution = 0.05;      // m per pixel
  geo::Vec2 origin{0, 0};        // m: pose of the lower-left pixel
  double yaw = 0;                // rad
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";  // trinary, scale (thresholded alike) or raw (values are percent)
};
struct RosOptions {
  double min_speck_area_m2 = 0;  // blocked regions smaller than this become free; 0 = off
  double close_gaps_m = 0;       // free gaps of at most this width are closed; 0 = off
};
struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row 0 at the top; colour averaged over R, G, B
};
GrayImage read_image(const std::string& path);  // binary or ASCII PGM (P5, P2), or PNG
GrayImage decode_image(const std::string& path, const std::string& bytes);  // the same from bytes; `path` names them
Grid ros_grid(const RosMapSpec& spec, const GrayImage& img);
Imported import_ros(const RosMapSpec& spec, const RosOptions& opt);

// ---- HouseExpo (JSON: verts, room_category, bbox)
struct HouseExpoOptions {
  double clearance_m = 0.4;    // a room's start and goal keep this far from walls
  double goal_radius_m = 0.75;
};
Imported import_houseexpo(const std::string& json_path, const HouseExpoOptions& opt);

}  // namespace deixis::mapimport
