#include "deixis/report/html_report.hpp"

#include <string>
#include <vector>
#include <string_view>

#include "deixis/common/version.hpp"
#include "assets.hpp"
#include "html_escape.hpp"
#include "report_charts.hpp"
#include "report_model.hpp"
#include "report_sections.hpp"

namespace deixis::report {

using json = nlohmann::json;

namespace {

// The template with each {{name}} replaced by its value, in one pass (a value
// is never scanned for placeholders). Unknown names are left out.
template <class Lookup>
std::string fill(std::string_view tpl, Lookup&& value) {
  std::string out;
  out.reserve(tpl.size());
  std::size_t at = 0;
  while (true) {
    const auto open = tpl.find("{{", at);
    if (open == std::string_view::npos) break;
    const auto close = tpl.find("}}", open);
    if (close == std::string_view::npos) break;
    out.append(tpl.substr(at, open - at));
    value(tpl.substr(open + 2, close - open - 2), out);
    at = close + 2;
  }
  out.append(tpl.substr(at));
  return out;
}

std::string page(const ReportModel& m, const std::string& title, const std::string& body, const json& data) {
  return fill(assets::page_html(), [&](std::string_view name, std::string& out) {
    if (name == "title") out += html_escape(title);
    else if (name == "css") out += assets::report_css();
    else if (name == "body") out += body;
    else if (name == "version") out += html_escape(deixis::version());
    else if (name == "code_version") out += html_escape(deixis::code_version());
    else if (name == "db") out += html_escape(m.db_path);
    else if (name == "libraries") out += html_escape(assets::library_versions());
    else if (name == "data") out += json_for_script(data);
    else if (name == "scripts")
      for (auto js : {assets::vega_js(), assets::vega_lite_js(), assets::vega_embed_js(), assets::report_js()}) {
        out += "<script>\n";
        out += js;
        out += "\n</script>\n";
      }
  });
}

}  // namespace

std::vector<HtmlPage> html_pages(const store::ResultStore& db, const HtmlReportOptions& opt) {
  const ReportModel m = gather_model(db, opt);
  std::vector<HtmlPage> out;
  std::string body;
  body.reserve(1 << 20);
  body += header_html(m, nullptr);
  for (auto* section : {summary_html, env_list_html, catalog_html, distributions_html, costs_html, paired_html, params_html})
    body += section(m);
  // Failures after the catalog question, as before.
  const auto at = body.find("<section id=\"distributions\">");
  body.insert(at == std::string::npos ? body.size() : at, failures_html(m, nullptr));
  out.push_back({"index.html", page(m, m.meta.name, body, index_data(m))});
  for (const auto& env : m.env_order) {
    const PageIndex pg = page_index(m, env);
    std::string b = header_html(m, &pg);
    b += environment_html(m, pg);
    b += pairs_html(m, pg);
    b += failures_html(m, &pg);
    b += drilldown_html(m, pg);
    out.push_back({m.env_files.at(env), page(m, m.meta.name + " · " + env, b, env_data(m, pg))});
  }
  return out;
}

std::string html_report(const store::ResultStore& db, const HtmlReportOptions& opt) {
  return html_pages(db, opt).front().html;
}

json meta_json(const store::ResultStore& db) {
  const auto& m = db.meta();
  json j;
  j["format"] = "deixis.result-meta.v1";
  j["experiment"] = m.name;
  j["config_hash"] = m.config_hash;
  try {
    j["config"] = json::parse(m.config_json);
  } catch (const json::exception&) {
    j["config"] = m.config_json;
  }
  j["code_version"] = m.code_version;
  j["host"] = m.host;
  j["created_utc"] = m.created_utc;
  j["updated_utc"] = m.updated_utc;
  json envs = json::array();
  for (const auto& e : db.environments()) envs.push_back({{"name", e.name}, {"file_hash", e.file_hash}});
  j["environments"] = envs;
  const auto s = db.summary();
  j["summary"] = {{"tasks", s.tasks}, {"done", s.done}, {"error", s.error}, {"crashed", s.crashed},
                  {"episodes", s.episodes}, {"successes", s.successes}, {"traces", s.traces}};
  json runs = json::array();
  for (const auto& r : db.runs())
    runs.push_back({{"started_utc", r.started_utc}, {"ended_utc", r.ended_utc}, {"code_version", r.code_version},
                    {"host", r.host}, {"status", r.status}, {"tasks_written", r.tasks_written}});
  j["runs"] = runs;
  return j;
}

}  // namespace deixis::report
