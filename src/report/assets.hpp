#pragma once
// Front-end files embedded at build time (src/report/assets.cmake): the pinned
// chart libraries from web/node_modules and the report's own script and style.
// Each is safe to place inside an inline <script> or <style> element.
#include <string_view>

namespace deixis::report::assets {

std::string_view vega_js();
std::string_view vega_lite_js();
std::string_view vega_embed_js();
std::string_view report_js();
std::string_view report_css();
std::string_view page_html();  // the page skeleton, {{name}} placeholders (report/html_report.cpp fills them)
std::string_view library_versions();  // "vega 6.2.0, vega-lite 6.4.1, vega-embed 7.1.0"

}  // namespace deixis::report::assets
