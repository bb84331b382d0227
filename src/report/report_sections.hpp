#pragma once
// The report's HTML sections, in page order, each from the model alone.
// Every name from a YAML file goes through html_escape.
#include <map>
#include <string>
#include <vector>

#include "report/report_model.hpp"

namespace deixis::report {

std::string header_html(const ReportModel& m);
std::string summary_html(const ReportModel& m);
std::string environments_html(const ReportModel& m);
std::string catalog_html(const ReportModel& m);
std::string failures_html(const ReportModel& m);
std::string costs_html(const ReportModel& m);
std::string paired_html(const ReportModel& m);
std::string params_html(const ReportModel& m);
std::string drilldown_html(const ReportModel& m);

}  // namespace deixis::report
