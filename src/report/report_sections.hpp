#pragma once
// The report's HTML sections, in page order, each from the model alone.
// Every name from a YAML file goes through html_escape.
#include <map>
#include <string>
#include <vector>

#include "report_model.hpp"

namespace deixis::report {

// `page`: an environment's page; null: the index.
std::string header_html(const ReportModel& m, const PageIndex* page);
// The index.
std::string summary_html(const ReportModel& m);
std::string env_list_html(const ReportModel& m);
std::string catalog_html(const ReportModel& m);
std::string failures_html(const ReportModel& m, const PageIndex* page);  // also on environment pages
std::string distributions_html(const ReportModel& m);
std::string costs_html(const ReportModel& m);
std::string paired_html(const ReportModel& m);
std::string params_html(const ReportModel& m);
// An environment's page.
std::string environment_html(const ReportModel& m, const PageIndex& page);
std::string pairs_html(const ReportModel& m, const PageIndex& page);
std::string drilldown_html(const ReportModel& m, const PageIndex& page);

}  // namespace deixis::report
