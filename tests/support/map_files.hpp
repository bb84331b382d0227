#pragma once
// Map files the importer tests write (tests/mapimport, tests/load): a Moving
// AI grid from its rows, an InputError's text, an axis-aligned ring.
#include <functional>
#include <string>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/geometry/types.hpp"
#include "support/test_paths.hpp"

// The suites take the short names with `using namespace deixis::test::maps;`.
namespace deixis::test::maps {

// The folder these files go to (one per test binary, removed at exit).
inline std::string dir() {
  static const std::string d = temp_dir("mapimport");
  return d;
}

// A `type octile` Moving AI map of `rows` (top row first), written as dir()/name.
inline std::string movingai(const std::string& name, const std::vector<std::string>& rows) {
  std::string s = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " + std::to_string(rows[0].size()) + "\nmap\n";
  for (const auto& r : rows) s += r + "\n";
  return write_temp_file(dir(), name, s);
}

// What f throws as an InputError, or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

inline geo::Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

}  // namespace deixis::test::maps
