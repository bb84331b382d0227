// Issue 8, item 6: untrusted names. Ids and labels written to break out of
// HTML, SVG, CSV, SQL and file paths go through validate -> draw -> episode
// -> run -> report. Nothing may be written outside the working and output
// folders, every output must hold the names as text (escaped, quoted, or
// bound as SQL parameters), and reading the outputs back must give the names
// exactly. Ids the environment format refuses (docs/environment-format.md,
// "Ids") are refused with a located message.
#include <sqlite3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deixis/store/result_store.hpp"
#include "support/csv_text.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

const std::string kEnvName = "../../escape <b>&amp;\"name\", 'x'/..";
const std::string kObstacle = "</svg><script>alert(\"obstacle\")</script>";
const std::string kLandmark = "<img src=x onerror=alert(1)>";
const std::string kLabel = "Line one\nline two </script><script>alert(2)</script> & \"q\", 'x'";
const std::string kStart = "../../start;\"x\",y <i>";
const std::string kGoal = "'); DROP TABLE tasks; --";
const std::string kEnvDescription = "</p><script>alert(3)</script> & more";
const std::string kExpDescription = "]]></title><script>alert(4)</script>";

// YAML double-quoted scalar of any text.
std::string yq(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string env_yaml() {
  return "name: " + yq(kEnvName) + "\ndescription: " + yq(kEnvDescription) +
         "\nboundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n"
         "obstacles:\n  - id: " + yq(kObstacle) + "\n    polygon: [[6, 1], [8, 1], [8, 2], [6, 2]]\n"
         "landmarks:\n  - id: " + yq(kLandmark) + "\n    label: " + yq(kLabel) + "\n    at: [9.7, 7.7]\n"
         "starts:\n  - id: " + yq(kStart) + "\n    at: [1, 1]\n    heading: 37\n"
         "goals:\n  - id: " + yq(kGoal) + "\n    at: [9, 7]\n    radius: 0.6\n";
}

std::map<std::string, std::string> row_map(const std::vector<std::vector<std::string>>& t, std::size_t r) {
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < t[0].size() && i < t[r].size(); ++i) m[t[0][i]] = t[r][i];
  return m;
}

// Every tag in an SVG document is one of the renderer's own.
void expect_only_svg_tags(const std::string& svg, const std::string& what) {
  static const std::set<std::string> allowed = {"svg", "g", "path", "polygon", "polyline", "circle", "line", "rect",
                                                "text", "title", "defs", "marker", "style", "desc", "ellipse", "tspan",
                                                "?xml", "!--"};
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    std::size_t j = i + 1;
    if (j < svg.size() && svg[j] == '/') ++j;
    std::size_t k = j;
    while (k < svg.size() && (std::isalnum(static_cast<unsigned char>(svg[k])) || svg[k] == '?' || svg[k] == '!' ||
                              svg[k] == '-'))
      ++k;
    const std::string name = svg.substr(j, k - j);
    EXPECT_TRUE(allowed.count(name)) << what << ": unexpected tag <" << name << "> at " << i << ": "
                                     << svg.substr(i, 60);
  }
}

// The names as they must appear in HTML/XML text. Written out here rather than
// calling render::xml_escape, so the escaper is not checked against itself.
std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

TEST(HostileNames, GoThroughEveryCommandAsTextAndNothingLeavesTheFolders) {
  // root/a/b/work: a name that escaped a folder by "../" would land in b, a or root.
  const std::string root = temp_dir("hostile");
  const std::string work = root + "/a/b/work";
  fs::create_directories(work);
  const std::string env = write_temp_file(work, "room.yaml", env_yaml());
  const std::string exp = write_temp_file(
      work, "hostile.yaml",
      "name: hostile\ndescription: " + yq(kExpDescription) + "\nenvironments: [room.yaml]\n"
      "primitive_sets: [approach_only]\nrepetitions: 2\nseed: 3\ntraces: 1\n"
      "planner:\n  max_commands: 2\n  max_expansions: 20\n");
  ChildOptions here = in_dir(work);

  auto r = run_deixis_with({"validate", "room.yaml"}, here);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis_with({"validate", "hostile.yaml", "--catalog", source_path("catalog")}, here);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis_with({"draw", "room.yaml", "--out", "map.svg"}, here);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis_with({"episode", "--env", "room.yaml", "--start", kStart, "--goal", kGoal, "--commands",
                       "approach:" + kLandmark, "--catalog", source_path("catalog"), "--svg", "episode.svg",
                       "--trace", "trace.csv", "--json"},
                      here);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  const auto ep = nlohmann::json::parse(r.out);
  EXPECT_EQ(ep["start"], kStart);
  EXPECT_EQ(ep["goal"], kGoal);
  EXPECT_EQ(ep["commands"][0]["landmark"], kLandmark);
  r = run_deixis_with({"run", "hostile.yaml", "--catalog", source_path("catalog"), "--progress", "none"}, here);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("results: results/hostile.db"), std::string::npos) << r.out;
  r = run_deixis_with({"report", "results/hostile.db", "--out", "report"}, here);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // --- files: only where they were asked for
  EXPECT_EQ(std::vector<std::string>{"a"}, [&] {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(root)) v.push_back(e.path().filename().string());
    return v;
  }());
  for (const auto& d : {root + "/a", root + "/a/b"}) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename().string());
    EXPECT_EQ(v.size(), 1u) << d << " holds a stray file";
  }
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(work)) files.insert(fs::relative(e.path(), work).string());
  for (const char* sqlite_side : {"results/hostile.db-wal", "results/hostile.db-shm"}) files.erase(sqlite_side);
  EXPECT_EQ(files, (std::set<std::string>{"room.yaml", "hostile.yaml", "map.svg", "episode.svg", "trace.csv", "results",
                                          "results/hostile.db", "report", "report/index.html", "report/episodes.csv",
                                          "report/tasks.csv", "report/coverage.csv", "report/meta.json"}));

  // --- SQL: every name stored exactly (bound parameters), the tables intact
  {
    const auto db = store::ResultStore::open_read_only(work + "/results/hostile.db", /*verify=*/true);
    const auto tasks = db.tasks({.episodes = true});
    ASSERT_EQ(tasks.size(), 1u);
    EXPECT_EQ(tasks[0].key.environment, kEnvName);
    EXPECT_EQ(tasks[0].key.start, kStart);
    EXPECT_EQ(tasks[0].key.goal, kGoal);
    EXPECT_EQ(tasks[0].episodes.size(), 2u);
    ASSERT_EQ(db.environments().size(), 1u);
    EXPECT_EQ(db.environments()[0].name, kEnvName);
    EXPECT_EQ(db.environments()[0].yaml, env_yaml());
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open_v2((work + "/results/hostile.db").c_str(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    int tables = 0;
    sqlite3_exec(
        raw, "SELECT count(*) FROM sqlite_schema WHERE type = 'table'",
        [](void* n, int, char** v, char**) {
          *static_cast<int*>(n) = std::atoi(v[0]);
          return 0;
        },
        &tables, nullptr);
    sqlite3_close(raw);
    EXPECT_GE(tables, 6);
    // The room is made so that one approach reaches the goal: the landmark's id and label are in the plan.
    EXPECT_EQ(tasks[0].plan.status, "found") << tasks[0].plan.detail;
    EXPECT_NE(tasks[0].plan.commands.find(nlohmann::json(kLandmark).dump()), std::string::npos) << tasks[0].plan.commands;
    EXPECT_NE(tasks[0].plan.words.find(kLabel), std::string::npos) << tasks[0].plan.words;
  }

  // --- CSV: quoted, and read back to the exact names (with the label's newline)
  const auto episodes = test::parse_csv(read_file(work + "/report/episodes.csv"));
  ASSERT_EQ(episodes.size(), 3u) << "header + 2 repetitions";
  for (std::size_t i = 1; i < episodes.size(); ++i) {
    ASSERT_EQ(episodes[i].size(), episodes[0].size()) << "row " << i << " has a wrong field count";
    const auto m = row_map(episodes, i);
    EXPECT_EQ(m.at("environment"), kEnvName);
    EXPECT_EQ(m.at("start"), kStart);
    EXPECT_EQ(m.at("goal"), kGoal);
  }
  const auto tasks_csv = test::parse_csv(read_file(work + "/report/tasks.csv"));
  ASSERT_EQ(tasks_csv.size(), 2u);
  ASSERT_EQ(tasks_csv[1].size(), tasks_csv[0].size());
  {
    const auto m = row_map(tasks_csv, 1);
    EXPECT_EQ(m.at("start"), kStart);
    EXPECT_EQ(m.at("commands"), "approach:" + kLandmark);
    EXPECT_NE(m.at("words").find(kLabel), std::string::npos) << m.at("words");
  }
  const auto coverage = test::parse_csv(read_file(work + "/report/coverage.csv"));
  ASSERT_EQ(coverage.size(), 2u);
  EXPECT_EQ(row_map(coverage, 1).at("environment"), kEnvName);
  // The trace CSV is numbers only.
  EXPECT_EQ(read_file(work + "/trace.csv").find_first_of("<>\"'"), std::string::npos);

  // --- JSON: parses, and holds the names exactly
  const auto meta = nlohmann::json::parse(read_file(work + "/report/meta.json"));
  ASSERT_EQ(meta["environments"].size(), 1u);
  EXPECT_EQ(meta["environments"][0]["name"], kEnvName);

  // --- SVG: only the renderer's tags; the names as escaped text
  for (const char* f : {"map.svg", "episode.svg"}) {
    const auto svg = read_file(work + "/" + f);
    ASSERT_FALSE(svg.empty()) << f;
    expect_only_svg_tags(svg, f);
    EXPECT_NE(svg.find(xml(kLandmark)), std::string::npos) << f;
    EXPECT_NE(svg.find(xml(kObstacle)), std::string::npos) << f;
    EXPECT_NE(svg.find(xml(kStart)), std::string::npos) << f;
    EXPECT_NE(svg.find(xml(kLabel)), std::string::npos) << f;
  }

  // --- HTML: no name became markup; each is there as text
  const auto html = read_file(work + "/report/index.html");
  for (const char* raw : {"<img src=x", "alert(1)>", "<script>alert", "</svg><script", "<b>&amp;", "<i>", "]]></title>"})
    EXPECT_EQ(html.find(raw), std::string::npos) << "unescaped: " << raw;
  for (const auto& name : {kEnvName, kStart, kGoal, kEnvDescription})
    EXPECT_NE(html.find(xml(name)), std::string::npos) << "missing as text: " << name;
  // The embedded data block cannot be closed from inside a string.
  const std::string open_tag = "<script type=\"application/json\" id=\"deixis-data\">";
  const auto data_at = html.find(open_tag);
  ASSERT_NE(data_at, std::string::npos);
  const auto data_end = html.find("</script>", data_at);
  ASSERT_NE(data_end, std::string::npos);
  const auto j = nlohmann::json::parse(html.substr(data_at + open_tag.size(), data_end - data_at - open_tag.size()));
  EXPECT_NE(j.dump().find(nlohmann::json(kGoal).dump()), std::string::npos);
}

// The few ids the format refuses, each at its place.
TEST(HostileNames, IdsThatCannotBeNamedOrShownAreRefused) {
  const std::string dir = temp_dir("hostile-bad");
  const std::string f = write_temp_file(dir, "bad_ids.yaml",
                                        "name: bad_ids\n"                                            // 1
                                        "boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]\n"             // 2
                                        "landmarks:\n"                                               // 3
                                        "  - {id: \"tv,radio\", at: [5, 8]}\n"                       // 4
                                        "  - {id: \"jamb+1\", at: [10, 4]}\n"                        // 5
                                        "  - {id: \"two\\nlines\", at: [0, 4]}\n"                    // 6
                                        "  - {id: \"=HYPERLINK(1)\", at: [5, 0]}\n"                  // 7
                                        "starts:\n"                                                  // 8
                                        "  - {id: \"tab\\there\", at: [1, 1]}\n"                     // 9
                                        "  - {id: \"@sum\", at: [2, 1]}\n"                           // 10
                                        "  - {id: \"bell\\a\", at: [3, 1]}\n"                        // 11
                                        "goals:\n"                                                   // 12
                                        "  - {id: \"-1\", at: [9, 7]}\n");                           // 13
  const auto r = run_deixis({"validate", f});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  auto has = [&](const std::string& prefix, const std::string& words) {
    std::istringstream in(r.err);
    for (std::string l; std::getline(in, l);)
      if (l.rfind(prefix, 0) == 0 && l.find(words) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(f + ":4:", "$.landmarks[0].id: landmark id must not contain ','")) << r.err;
  EXPECT_TRUE(has(f + ":5:", "$.landmarks[1].id: landmark id must not contain '+'")) << r.err;
  EXPECT_TRUE(has(f + ":6:", "$.landmarks[2].id: landmark id must not contain a line break")) << r.err;
  EXPECT_TRUE(has(f + ":7:", "$.landmarks[3].id: landmark id must not start with '='")) << r.err;
  EXPECT_TRUE(has(f + ":9:", "$.starts[0].id: start id must not contain a tab")) << r.err;
  EXPECT_TRUE(has(f + ":10:", "$.starts[1].id: start id must not start with '@'")) << r.err;
  EXPECT_TRUE(has(f + ":11:", "$.starts[2].id: ")) << r.err;  // a control character: the loader's own check
  EXPECT_TRUE(has(f + ":13:", "$.goals[0].id: goal id must not start with '-'")) << r.err;
  // Every problem is one line: none of the message lines is a continuation.
  std::istringstream in(r.err);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) {
      EXPECT_TRUE(l.rfind(f + ":", 0) == 0 || l.find("file(s) checked") != std::string::npos) << l;
    }
  }
}

}  // namespace
}  // namespace deixis::test
