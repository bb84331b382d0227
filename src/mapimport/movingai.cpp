// Moving AI benchmark maps (.map) and scenarios (.scen), https://movingai.com/benchmarks/formats.html
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "deixis/common/error.hpp"
#include "deixis/mapimport/import.hpp"
#include "text.hpp"

namespace deixis::mapimport {

Grid read_movingai_map(const std::string& path, double cell_size_m) {
  return parse_movingai_map(read_lines(path), path, cell_size_m);
}

Grid parse_movingai_map(const std::vector<std::string>& lines, const std::string& path, double cell_size_m) {
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    throw Error(ErrorKind::bad_input, fmt::format("the cell size must be a positive number of metres, got {}", cell_size_m));
  long height = -1, width = -1;
  size_t i = 0;
  bool map_seen = false;
  for (; i < lines.size() && !map_seen; ++i) {
    std::istringstream in(lines[i]);
    std::string key;
    in >> key;
    if (key.empty()) continue;
    if (key == "map") {
      map_seen = true;
    } else if (key == "type") {
      std::string t;
      in >> t;
      if (t != "octile") fail(path, static_cast<int>(i) + 1, 6, fmt::format("map type '{}' is not supported (only octile)", t));
    } else if (key == "height" || key == "width") {
      long v = -1;
      if (!(in >> v) || v <= 0 || v > 100000)
        fail(path, static_cast<int>(i) + 1, static_cast<int>(key.size()) + 2,
             fmt::format("{} must be a whole number of cells in 1..100000", key));
      (key == "height" ? height : width) = v;
    } else {
      fail(path, static_cast<int>(i) + 1, 1,
           fmt::format("unexpected '{}' in the header (expected type, height, width, then map)", key));
    }
  }
  if (!map_seen) fail(path, static_cast<int>(lines.size()), 1, "no 'map' line: the header must end with 'map'");
  if (height < 0 || width < 0) fail(path, static_cast<int>(i), 1, "the header needs height and width before 'map'");
  if (lines.size() - i < static_cast<size_t>(height))
    fail(path, static_cast<int>(lines.size()) + 1, 1,
         fmt::format("the map has {} rows, the header says height {}", lines.size() - i, height));
  Grid g;
  g.width = static_cast<int>(width);
  g.height = static_cast<int>(height);
  g.cell_size = cell_size_m;
  g.blocked.assign(static_cast<size_t>(width) * height, 0);
  for (long row = 0; row < height; ++row) {
    const std::string& s = lines[i + static_cast<size_t>(row)];
    const int ln = static_cast<int>(i + static_cast<size_t>(row)) + 1;
    if (static_cast<long>(s.size()) != width)
      fail(path, ln, static_cast<int>(std::min<size_t>(s.size(), static_cast<size_t>(width))) + 1,
           fmt::format("row {} has {} cells, the header says width {}", row, s.size(), width));
    for (long c = 0; c < width; ++c) {
      const char ch = s[static_cast<size_t>(c)];
      bool blocked;
      if (ch == '.' || ch == 'G' || ch == 'S') blocked = false;  // S: swamp, passable
      else if (ch == '@' || ch == 'O' || ch == 'T' || ch == 'W') blocked = true;
      else fail(path, ln, static_cast<int>(c) + 1,
                fmt::format("unknown terrain '{}' (free: . G S; blocked: @ O T W)", printable(ch)));
      // File rows run down from the top; grid rows run up.
      g.set(static_cast<int>(c), static_cast<int>(height - 1 - row), blocked);
    }
  }
  for (size_t k = i + static_cast<size_t>(height); k < lines.size(); ++k)
    if (lines[k].find_first_not_of(" \t") != std::string::npos)
      fail(path, static_cast<int>(k) + 1, 1, fmt::format("text after the {} rows of the map", height));
  return g;
}

std::vector<Scenario> read_movingai_scen(const std::string& path) { return parse_movingai_scen(read_lines(path), path); }

std::vector<Scenario> parse_movingai_scen(const std::vector<std::string>& lines, const std::string& path) {
  std::vector<Scenario> out;
  size_t i = 0;
  while (i < lines.size() && lines[i].find_first_not_of(" \t") == std::string::npos) ++i;
  {
    std::istringstream in(i < lines.size() ? lines[i] : "");
    std::string v;
    double ver = 0;
    if (!(in >> v >> ver) || v != "version")
      fail(path, static_cast<int>(i) + 1, 1, "a scenario file starts with 'version 1'");
  }
  for (size_t k = i + 1; k < lines.size(); ++k) {
    const std::string& s = lines[k];
    if (s.find_first_not_of(" \t") == std::string::npos) continue;
    const int ln = static_cast<int>(k) + 1;
    // Tab-separated (a map name may hold spaces); whitespace when there is no tab.
    std::vector<std::pair<std::string, int>> f;  // field, column
    if (s.find('\t') != std::string::npos) {
      size_t b = 0;
      while (true) {
        const size_t e = s.find('\t', b);
        f.emplace_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b), static_cast<int>(b) + 1);
        if (e == std::string::npos) break;
        b = e + 1;
      }
    } else {
      size_t b = s.find_first_not_of(' ');
      while (b != std::string::npos) {
        const size_t e = s.find(' ', b);
        f.emplace_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b), static_cast<int>(b) + 1);
        b = e == std::string::npos ? e : s.find_first_not_of(' ', e);
      }
    }
    if (f.size() != 9)
      fail(path, ln, 1, fmt::format("expected 9 fields (bucket map width height start_x start_y goal_x goal_y "
                                    "optimal_length), got {}", f.size()));
    auto integer = [&](int n, const char* what) {
      try {
        size_t used = 0;
        const long v = std::stol(f[static_cast<size_t>(n)].first, &used);
        if (used == f[static_cast<size_t>(n)].first.size() && v >= 0 && v <= 1000000) return static_cast<int>(v);
      } catch (const std::exception&) {
      }
      fail(path, ln, f[static_cast<size_t>(n)].second, fmt::format("{} must be a whole number >= 0, got '{}'", what,
                                                                   f[static_cast<size_t>(n)].first));
    };
    Scenario sc;
    sc.k = static_cast<int>(out.size()) + 1;
    sc.line = ln;
    sc.bucket = integer(0, "bucket");
    sc.map = f[1].first;
    sc.map_width = integer(2, "width");
    sc.map_height = integer(3, "height");
    sc.start_x = integer(4, "start_x");
    sc.start_y = integer(5, "start_y");
    sc.goal_x = integer(6, "goal_x");
    sc.goal_y = integer(7, "goal_y");
    try {
      sc.optimal_length = std::stod(f[8].first);
    } catch (const std::exception&) {
      fail(path, ln, f[8].second, fmt::format("optimal_length must be a number, got '{}'", f[8].first));
    }
    if (sc.start_x >= sc.map_width || sc.goal_x >= sc.map_width || sc.start_y >= sc.map_height ||
        sc.goal_y >= sc.map_height)
      fail(path, ln, f[4].second, fmt::format("a cell lies outside the {} x {} map", sc.map_width, sc.map_height));
    out.push_back(std::move(sc));
  }
  return out;
}

std::vector<Scenario> spread_over_buckets(std::vector<Scenario> s, int pairs) {
  std::stable_sort(s.begin(), s.end(), [](const Scenario& a, const Scenario& b) { return a.bucket < b.bucket; });
  if (pairs <= 0 || static_cast<size_t>(pairs) >= s.size()) return s;
  std::vector<Scenario> out;
  const size_t m = s.size(), n = static_cast<size_t>(pairs);
  for (size_t i = 0; i < n; ++i) out.push_back(s[(2 * i + 1) * m / (2 * n)]);  // the middle of each of n equal runs
  return out;
}

Imported import_movingai(const std::string& map_path, const MovingAiOptions& opt) {
  return import_movingai_lines(read_lines(map_path), map_path,
                               opt.scen_path.empty() ? std::vector<std::string>{} : read_lines(opt.scen_path), opt);
}

Imported import_movingai_lines(const std::vector<std::string>& map_lines, const std::string& map_path,
                               const std::vector<std::string>& scen_lines, const MovingAiOptions& opt) {
  const Grid g = parse_movingai_map(map_lines, map_path, opt.cell_size_m);
  Imported im = grid_environment(g, map_path);
  im.notes.insert(im.notes.begin(),
                  fmt::format("Imported from the Moving AI map {} ({} x {} cells, cell size {} m; . G S free, @ O T W "
                              "blocked; x east from the left column, y north from the bottom row).",
                              map_path, g.width, g.height, g.cell_size));
  if (opt.scen_path.empty()) return im;
  const auto all = parse_movingai_scen(scen_lines, opt.scen_path);
  for (const auto& s : all)
    if (s.map_width != g.width || s.map_height != g.height)
      fail(opt.scen_path, s.line, 1,
           fmt::format("the scenario is for a {} x {} map, {} is {} x {}", s.map_width, s.map_height, map_path,
                       g.width, g.height));
  const auto kept = spread_over_buckets(all, opt.pairs);
  for (const auto& s : kept) {
    // Scenario cells count rows from the top.
    const geo::Vec2 a = g.cell_centre(s.start_x, g.height - 1 - s.start_y);
    const geo::Vec2 b = g.cell_centre(s.goal_x, g.height - 1 - s.goal_y);
    world::Start st;
    st.id = fmt::format("s{}", s.k);
    st.at = a;
    st.heading = (b - a).norm() > 0 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : 0.0;
    im.env.starts.push_back(st);
    world::Goal go;
    go.id = fmt::format("g{}", s.k);
    go.at = b;
    go.radius = opt.goal_radius_m;
    im.env.goals.push_back(go);
  }
  im.has_starts_goals = true;
  im.notes.push_back(fmt::format("Scenarios from {}: {} of {} kept{} (scenario k, the k-th line after 'version', gives "
                                 "start s<k> and goal g<k> at cell centres, the start facing its goal).",
                                 opt.scen_path, kept.size(), all.size(),
                                 opt.pairs > 0 ? ", evenly spread over the buckets" : ""));
  return im;
}

}  // namespace deixis::mapimport
