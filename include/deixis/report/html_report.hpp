#pragma once
// The HTML report of a result set: one self-contained page (CSS, scripts, data
// and maps inline; it fetches nothing, so it works offline and from file://).
// Maps are SVG drawn from the stored environment files; charts are Vega-Lite
// specs rendered in the page by the embedded Vega libraries. Every id, label
// and description is escaped (docs/reports.md).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"

namespace deixis::report {

struct HtmlReportOptions {
  std::size_t max_traces = 600;         // traced episodes embedded for paths and drill-down (first in task order)
  std::size_t max_series_points = 300;  // samples per embedded time series (evenly thinned)
  std::size_t max_path_points = 250;    // vertices per executed path drawn on a map
  double map_width_px = 540;            // widest map; tall environments are drawn narrower
};

// The page. Reads the store in one pass (one read transaction).
std::string html_report(const store::ResultStore& db, const HtmlReportOptions& opt = {});

// What a result set is (experiment, config, code version, host, dates, runs,
// environment file hashes, counts): meta.json beside the CSVs. compare reads it
// next to a baseline episodes.csv to check the configuration.
nlohmann::json meta_json(const store::ResultStore& db);

}  // namespace deixis::report
