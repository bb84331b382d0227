#pragma once
// The data behind the report's charts and interactive parts: the JSON block
// that report.js reads (its chart specs are there, beside the code that draws them).
#include <nlohmann/json.hpp>

#include "report_model.hpp"

namespace deixis::report {

nlohmann::json index_data(const ReportModel& m);
nlohmann::json env_data(const ReportModel& m, const PageIndex& page);
nlohmann::json params_json(const ReportModel& m);  // the parameter study's rows (empty without a sweep)

}  // namespace deixis::report
