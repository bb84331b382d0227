// deixis compare BASE CURRENT [--html FILE] [--tolerance X]: a regression check
// of two result sets (exit 0 no regression, 1 regression, 2 error). Rules: docs/reports.md.
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "app/output.hpp"
#include "deixis/report/compare.hpp"

namespace deixis::app {

void add_compare(CLI::App& app, int& exit_code) {
  struct Args {
    std::string base, current, html;
    double tolerance = -1, alpha = 0.05;
    bool allow_missing = false, unpaired = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare two result sets scenario by scenario (a CI regression gate): exit 0 when no success rate or coverage "
      "dropped, 1 on a regression, 2 on an error. BASE and CURRENT: a results database, an episodes.csv (meta.json "
      "beside it is read for the config) or a report folder");
  cmd->add_option("base", a->base, "Baseline result set")->required();
  cmd->add_option("current", a->current, "Result set to check")->required();
  cmd->add_option("--html", a->html, "Also write the comparison as a self-contained HTML page");
  cmd->add_option("--tolerance", a->tolerance,
                  "Largest allowed drop of a rate, as a fraction (0.05 = 5 points); default: any drop that is "
                  "significant (one-sided exact McNemar test at --alpha)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--alpha", a->alpha, "Significance level of the default rule")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_flag("--allow-missing", a->allow_missing,
                "Scenarios of BASE missing from CURRENT are not a regression (default: they are)");
  cmd->add_flag("--unpaired", a->unpaired,
                "Compare results of different experiments (name, seed, repetitions, configuration); default: refused");
  cmd->callback([a, &exit_code] {
    try {
      const auto base = report::load_result_set(a->base);
      const auto current = report::load_result_set(a->current);
      report::CompareOptions opt;
      if (a->tolerance >= 0) opt.tolerance = a->tolerance;
      opt.alpha = a->alpha;
      opt.allow_missing = a->allow_missing;
      opt.unpaired = a->unpaired;
      const auto result = report::compare(base, current, opt);
      for (const auto& w : result.warnings) std::fprintf(stderr, "deixis compare: warning: %s\n", w.c_str());
      const std::string text = report::compare_text(result);
      std::fwrite(text.data(), 1, text.size(), stdout);
      if (!a->html.empty()) {
        write_file_atomic(a->html, report::compare_html(result));
        std::printf("%s\n", a->html.c_str());
      }
      exit_code = result.regressed ? 1 : 0;
    } catch (const report::DifferentExperiments& e) {
      std::fprintf(stderr, "deixis compare: error: %s (--unpaired compares them anyway)\n", e.what());
      exit_code = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "deixis compare: error: %s\n", e.what());
      exit_code = 2;
    }
  });
}

}  // namespace deixis::app
