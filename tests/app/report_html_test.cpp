// The HTML report of a real sweep in headless Chromium: the real binary runs
// experiments/smoke.yaml into a temporary database and writes the report; the
// page must finish drawing (body data-rendered="true"), hold the Vega charts
// and the SVG maps, and a screenshot of it must not be blank. A hostile label
// (<script>...</script>) in a small sweep must show as text.
// Needs Debian's chromium (scripts/install-deps --with browser; scripts/test
// installs it). DEIXIS_SKIP_BROWSER=1 skips the browser checks on purpose.
#include <dlfcn.h>
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/chromium.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

// The page's <body ...> start tag (its attributes tell whether it rendered).
std::string body_tag(const std::string& dom) {
  const auto a = dom.find("<body");
  return a == std::string::npos ? "" : dom.substr(a, dom.find('>', a) - a + 1);
}

// The page's <html ...> start tag (the console-error counter writes on it).
std::string html_tag(const std::string& dom) {
  const auto a = dom.find("<html");
  return a == std::string::npos ? "" : dom.substr(a, dom.find('>', a) - a + 1);
}

// Where the chart `id` holds a drawn Vega SVG (npos if it holds none).
std::size_t drawn_chart(const std::string& dom, const std::string& id) {
  const auto a = dom.find("id=\"" + id + "\"");
  if (a == std::string::npos) return a;
  const auto marks = dom.find("class=\"marks\"", a);
  const auto next = dom.find("<div class=\"chart\" id=", a + 1);  // the next chart's box
  return marks != std::string::npos && (next == std::string::npos || marks < next) ? marks : std::string::npos;
}

std::string dump_dom(const std::string& dir, const std::string& page) {
  auto args = chromium_args(dir, "dom");
  args.push_back("--dump-dom");
  args.push_back("file://" + page);
  const std::string out = dir + "/dom.html";
  EXPECT_EQ(run_program(args, out), 0);
  return read_file(out);
}

// A decoded 8-bit RGB(A) PNG (what Chromium writes), via the system zlib
// loaded at run time (no build dependency).
struct Image {
  unsigned width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;
};

unsigned be32(const std::string& s, std::size_t at) {
  return (unsigned char)s[at] << 24 | (unsigned char)s[at + 1] << 16 | (unsigned char)s[at + 2] << 8 | (unsigned char)s[at + 3];
}

Image decode_png(const std::string& bytes) {
  Image img;
  if (bytes.size() < 33 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return img;
  std::string idat;
  int colour_type = -1, depth = 0, interlace = 0;
  for (std::size_t p = 8; p + 12 <= bytes.size();) {
    const unsigned n = be32(bytes, p);
    const std::string type = bytes.substr(p + 4, 4);
    if (type == "IHDR") {
      img.width = be32(bytes, p + 8);
      img.height = be32(bytes, p + 12);
      depth = (unsigned char)bytes[p + 16];
      colour_type = (unsigned char)bytes[p + 17];
      interlace = (unsigned char)bytes[p + 20];
    } else if (type == "IDAT") {
      idat += bytes.substr(p + 8, n);
    }
    p += 12 + n;
  }
  if (depth != 8 || interlace != 0 || (colour_type != 2 && colour_type != 6)) return {};
  img.channels = colour_type == 6 ? 4 : 3;
  void* z = dlopen("libz.so.1", RTLD_NOW);
  if (!z) return {};
  using Uncompress = int (*)(unsigned char*, unsigned long*, const unsigned char*, unsigned long);
  auto uncompress = reinterpret_cast<Uncompress>(dlsym(z, "uncompress"));
  const std::size_t stride = std::size_t(img.width) * img.channels;
  std::vector<unsigned char> raw((stride + 1) * img.height);
  unsigned long raw_len = raw.size();
  if (!uncompress || uncompress(raw.data(), &raw_len, reinterpret_cast<const unsigned char*>(idat.data()), idat.size()) != 0 ||
      raw_len != raw.size())
    return {};
  img.pixels.assign(stride * img.height, 0);
  const unsigned bpp = img.channels;
  for (unsigned y = 0; y < img.height; ++y) {
    const unsigned char f = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* out = &img.pixels[y * stride];
    const unsigned char* up = y ? &img.pixels[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= bpp ? out[i - bpp] : 0, b = up ? up[i] : 0, c = (up && i >= bpp) ? up[i - bpp] : 0;
      int pred = 0;
      switch (f) {
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: pred = 0;
      }
      out[i] = static_cast<unsigned char>(in[i] + pred);
    }
  }
  return img;
}

std::string run_smoke_report(const std::string& dir) {
  auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/smoke.db", "--threads", "2",
                       "--progress", "none"},
                      source_dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"report", dir + "/smoke.db", "--out", dir + "/report"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(dir + "/report/index.html\n"), std::string::npos) << r.out;
  return dir + "/report/index.html";
}

TEST(ReportHtml, SmokeSweepRendersInHeadlessChromium) {
  const auto dir = temp_dir("report-html");
  const auto page = run_smoke_report(dir);
  const auto html = read_file(page);
  ASSERT_FALSE(html.empty());
  // An index and one page per environment (open field and U trap), each with its map.
  EXPECT_EQ(count(html, "class=\"deixis-map\""), 0u);
  EXPECT_NE(html.find("href=\"env-u_trap.html\""), std::string::npos);
  for (const char* env : {"crisman1993_open_field", "u_trap"})
    EXPECT_EQ(count(read_file(dir + "/report/env-" + env + ".html"), "class=\"deixis-map\""), 1u) << env;
  if (browser_skipped()) GTEST_SKIP() << "DEIXIS_SKIP_BROWSER=1";
  ASSERT_FALSE(find_chromium().empty()) << "chromium is not installed: run scripts/install-deps --with browser";

  const auto dom = dump_dom(dir, page);
  EXPECT_NE(body_tag(dom).find("data-rendered=\"true\""), std::string::npos)
      << "the page did not finish drawing its charts: " << body_tag(dom);
  // The page counts script and console errors on <html data-console-errors>.
  EXPECT_EQ(html_tag(dom).find("data-console-errors"), std::string::npos) << html_tag(dom);
  EXPECT_GE(count(dom, "class=\"marks\""), 7u) << "Vega charts (SVG) of the index missing";
  EXPECT_NE(drawn_chart(dom, "chart-costs"), std::string::npos) << "the planning-cost chart did not draw";
  // The paired comparison of the two sets, per environment.
  EXPECT_EQ(count(dom, "class=\"n mcnemar-p\""), 2u);
  EXPECT_NE(dom.find("<span class=\"cell-key budget\">unknown</span>"), std::string::npos) << "legend entry";
  EXPECT_EQ(count(dom, "class=\"chart chart-error\""), 0u);
  EXPECT_NE(drawn_chart(dom, "chart-distributions"), std::string::npos) << "the distributions chart did not draw";
  const auto env_dom = dump_dom(dir, dir + "/report/env-u_trap.html");
  EXPECT_NE(body_tag(env_dom).find("data-rendered=\"true\""), std::string::npos) << body_tag(env_dom);
  EXPECT_EQ(html_tag(env_dom).find("data-console-errors"), std::string::npos) << html_tag(env_dom);
  EXPECT_GE(count(env_dom, "class=\"deixis-map\""), 2u) << "the map and the drill-down's copy";
  EXPECT_NE(env_dom.find("class=\"trace t0 on\""), std::string::npos) << "the drill-down shows the first trace";
  EXPECT_NE(env_dom.find("deixis episode --env environments/u_trap.yaml"), std::string::npos) << "the replay command";

  auto args = chromium_args(dir, "shot");
  args.push_back("--window-size=1400,2200");
  args.push_back("--screenshot=" + dir + "/shot.png");
  args.push_back("file://" + page);
  ASSERT_EQ(run_program(args, dir + "/shot.log"), 0);
  const Image img = decode_png(read_file(dir + "/shot.png"));
  ASSERT_EQ(img.width, 1400u);
  ASSERT_EQ(img.height, 2200u);
  std::set<unsigned> colours;
  std::size_t background = 0, n = 0;
  const unsigned char* bg = &img.pixels[0];
  for (std::size_t i = 0; i + img.channels <= img.pixels.size(); i += img.channels * 7) {
    const unsigned char* p = &img.pixels[i];
    colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    if (std::memcmp(p, bg, 3) == 0) ++background;
    ++n;
  }
  EXPECT_GE(colours.size(), 200u) << "the screenshot looks blank";
  EXPECT_LT(background, n * 95 / 100) << "the screenshot is almost all background";
}

// A budget_exhausted pair (unknown) renders in its own style, distinct from
// no_plan (proved), and coverage shows as a range; the page draws without errors.
TEST(ReportHtml, UnknownPairsRenderApartFromProvedNone) {
  const auto dir = temp_dir("report-unknown");
  auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/s.db", "--threads", "2",
                       "--progress", "none"},
                      source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One found pair becomes unknown, as the planner records it when a budget runs out.
  const std::string sql =
      "UPDATE tasks SET plan_status = 'budget_exhausted', plan_budget = 'max_expansions', plan_commands = '[]', "
      "plan_n_commands = 0 WHERE task_id = (SELECT task_id FROM tasks WHERE environment = 'u_trap' AND "
      "primitive_set = 'paper' ORDER BY task_id LIMIT 1); UPDATE episodes SET outcome = 'budget_exhausted', "
      "success = 0 WHERE task_id IN (SELECT task_id FROM tasks WHERE plan_status = 'budget_exhausted');"
      // And one proved none, beside it (the smoke sweep plans every pair).
      "UPDATE tasks SET plan_status = 'no_plan', plan_commands = '[]', plan_n_commands = 0 WHERE environment = "
      "'u_trap' AND primitive_set = 'approach_only' AND start_id = 'west' AND goal_id = 'behind_u'; "
      "UPDATE episodes SET outcome = 'no_plan', success = 0 WHERE task_id IN (SELECT task_id FROM tasks WHERE "
      "plan_status = 'no_plan');";
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir + "/s.db").c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_free(err);
    EXPECT_EQ(sqlite3_changes(db), 2) << "the no_plan pair's two episodes";
    sqlite3_close(db);
  }
  r = run_deixis({"report", dir + "/s.db", "--out", dir + "/report"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto html = read_file(dir + "/report/env-u_trap.html");
  EXPECT_EQ(count(html, "class=\"cell budget\""), 1u);
  EXPECT_NE(read_file(dir + "/report/index.html").find("<b class=\"coverage\">50–100%</b>"), std::string::npos)
      << "u_trap x paper: 1 of 2 covered, 1 unknown";
  const auto cov = read_file(dir + "/report/coverage.csv");
  EXPECT_NE(cov.find("u_trap,paper,{},2,2,1,1,"), std::string::npos) << cov;
  if (browser_skipped()) GTEST_SKIP() << "DEIXIS_SKIP_BROWSER=1";
  ASSERT_FALSE(find_chromium().empty()) << "chromium is not installed: run scripts/install-deps --with browser";
  const auto dom = dump_dom(dir, dir + "/report/env-u_trap.html");
  EXPECT_NE(body_tag(dom).find("data-rendered=\"true\""), std::string::npos) << body_tag(dom);
  EXPECT_EQ(html_tag(dom).find("data-console-errors"), std::string::npos) << html_tag(dom);
  EXPECT_EQ(count(dom, "class=\"cell budget\""), 1u);
  EXPECT_GE(count(dom, "class=\"cell noplan\""), 1u) << "u_trap x approach_only has no plan (proved)";
}

TEST(ReportHtml, HostileLabelShowsAsText) {
  const auto dir = temp_dir("report-hostile");
  const std::string exp = write_temp_file(dir, "hostile.yaml",
                                          "name: hostile\n"
                                          "environments: [" + source_path("tests/data/envs/good/script_label.yaml") + "]\n"
                                          "primitive_sets: [approach_only]\n"
                                          "robot: crisman1993\n"
                                          "repetitions: 1\n"
                                          "seed: 3\n"
                                          "traces: 1\n"
                                          "planner:\n  max_commands: 2\n  max_expansions: 20\n");
  auto r = run_deixis({"run", exp, "--db", dir + "/h.db", "--threads", "1", "--progress", "none"}, source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"report", dir + "/h.db", "--out", dir + "/report"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto html = read_file(dir + "/report/env-script_label.html");
  EXPECT_EQ(html.find("<script>alert("), std::string::npos);
  EXPECT_EQ(read_file(dir + "/report/index.html").find("<script>alert("), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("Television &amp; &quot;remote&quot;"), std::string::npos);
  if (browser_skipped()) GTEST_SKIP() << "DEIXIS_SKIP_BROWSER=1";
  ASSERT_FALSE(find_chromium().empty()) << "chromium is not installed: run scripts/install-deps --with browser";
  const auto dom = dump_dom(dir, dir + "/report/env-script_label.html");
  EXPECT_NE(body_tag(dom).find("data-rendered=\"true\""), std::string::npos) << body_tag(dom);
  // Had a label become markup, the serialized DOM would hold a script element with it.
  EXPECT_EQ(dom.find("<script>alert("), std::string::npos);
  EXPECT_NE(dom.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos) << "the label is shown as text";
}

// A failed run in the drill-down: the page opened with #outcome=failed filters
// the runs to the failures and shows the first one with its failure point (a
// cross on the map where the trace ends, a rule on the time plots) and the
// command that replays it.
TEST(ReportHtml, DrillDownFilteredToAFailureShowsItsFailurePoint) {
  const auto dir = temp_dir("report-failure");
  auto r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--db", dir + "/s.db", "--threads", "2",
                       "--progress", "none"},
                      source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One traced run (repetition 0) of u_trap x paper becomes a collision, as a failed run is stored.
  const std::string sql =
      "UPDATE episodes SET outcome = 'collision', success = 0, detail = 'hit the U trap wall' WHERE repetition = 0 "
      "AND task_id = (SELECT task_id FROM tasks WHERE environment = 'u_trap' AND primitive_set = 'paper' ORDER BY "
      "task_id LIMIT 1);";
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir + "/s.db").c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_free(err);
    EXPECT_EQ(sqlite3_changes(db), 1);
    sqlite3_close(db);
  }
  r = run_deixis({"report", dir + "/s.db", "--out", dir + "/report"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto html = read_file(dir + "/report/env-u_trap.html");
  EXPECT_NE(html.find("data-class=\"collision\""), std::string::npos);
  EXPECT_NE(html.find("hit the U trap wall"), std::string::npos) << "the individual reason behind the click";
  if (browser_skipped()) GTEST_SKIP() << "DEIXIS_SKIP_BROWSER=1";
  ASSERT_FALSE(find_chromium().empty()) << "chromium is not installed: run scripts/install-deps --with browser";
  const auto dom = dump_dom(dir, dir + "/report/env-u_trap.html#outcome=failed");
  EXPECT_NE(body_tag(dom).find("data-rendered=\"true\""), std::string::npos) << body_tag(dom);
  EXPECT_EQ(html_tag(dom).find("data-console-errors"), std::string::npos) << html_tag(dom);
  EXPECT_NE(dom.find("<span id=\"drill-count\">1 run</span>"), std::string::npos) << "the filter leaves the one failure";
  EXPECT_NE(dom.find("id=\"drill-outcome-text\">collision</span>"), std::string::npos);
  const auto map = dom.find("id=\"drill-map\"");
  ASSERT_NE(map, std::string::npos);
  const std::string drill = dom.substr(map, dom.find("id=\"drill-facts\"", map) - map);
  const auto on = drill.find(" on\">");
  ASSERT_NE(on, std::string::npos) << "a trace is shown";
  EXPECT_NE(drill.find("class=\"failure-point\"", on), std::string::npos) << "the failure point on the map";
  EXPECT_NE(drill.find(">collision</text>", on), std::string::npos);
  EXPECT_NE(drawn_chart(dom, "chart-cameras"), std::string::npos);
  EXPECT_NE(dom.find("--seed "), std::string::npos) << "the replay command";
}

}  // namespace
}  // namespace deixis::test
