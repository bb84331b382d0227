// Every bundled map is readable: `deixis draw` (the real binary) draws each
// environment of environments/ and catalog/, and headless Chromium measures
// the drawn labels (getBBox): every label lies inside the drawing, no two
// overlap, and every start and goal has one.
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/chromium.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

// Lists, per map, its labels that leave the frame or overlap another, and the
// counts of start/goal marks and labels, on <body data-result>.
constexpr const char* kCheck = R"(<script>
var out = [];
document.querySelectorAll('div.map').forEach(function (d) {
  var svg = d.querySelector('svg'), vb = svg.viewBox.baseVal, boxes = [];
  svg.querySelectorAll('text.label').forEach(function (t) {
    var b = t.getBBox();
    boxes.push([b.x, b.y, b.x + b.width, b.y + b.height, t.textContent]);
  });
  boxes.forEach(function (b, i) {
    if (b[0] < 0 || b[1] < 0 || b[2] > vb.width || b[3] > vb.height) out.push(d.dataset.name + ': outside: ' + b[4]);
    for (var j = i + 1; j < boxes.length; ++j) {
      var c = boxes[j];
      if (b[0] < c[2] && c[0] < b[2] && b[1] < c[3] && c[1] < b[3]) out.push(d.dataset.name + ': overlap: ' + b[4] + ' / ' + c[4]);
    }
  });
  out.push('count ' + d.dataset.name + ' ' + svg.querySelectorAll('g.start').length + ' ' +
           svg.querySelectorAll('text.label-start').length + ' ' + svg.querySelectorAll('g.goal').length + ' ' +
           svg.querySelectorAll('text.label-goal').length + ' ' + boxes.length);
});
document.body.setAttribute('data-result', out.join('\n'));
</script>)";

TEST(MapLabels, EveryBundledMapHasItsLabelsInsideTheFrameAndApart) {
  if (browser_skipped()) GTEST_SKIP() << "DEIXIS_SKIP_BROWSER=1";
  ASSERT_FALSE(find_chromium().empty()) << "chromium is not installed: run scripts/install-deps --with browser";
  const auto dir = temp_dir("map-labels");
  std::vector<std::string> files;
  for (const char* folder : {"environments", "catalog"})
    for (const auto& e : fs::recursive_directory_iterator(source_path(folder))) {
      if (e.path().extension() != ".yaml") continue;
      const std::string text = read_file(e.path().string());
      if (text.find("boundary:") != std::string::npos) files.push_back(e.path().string());  // an environment
    }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 9u);
  std::string page = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"></head><body>";
  for (const auto& f : files) {
    const std::string name = fs::path(f).stem().string();
    const std::string svg = dir + "/" + name + ".svg";
    const auto r = run_deixis({"draw", f, "--out", svg});
    ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
    std::string text = read_file(svg);
    text = text.substr(text.find("<svg"));
    page += "<div class=\"map\" data-name=\"" + name + "\">" + text + "</div>";
  }
  page += kCheck;
  page += "</body></html>";
  const std::string html = write_temp_file(dir, "labels.html", page);
  const std::string dom = dump_dom_url(dir, "file://" + html);
  const std::string result = dom_attribute(dom, "data-result");
  ASSERT_FALSE(result.empty()) << "the check did not run";
  std::istringstream in(result);
  int maps = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("count ", 0) != 0) {
      ADD_FAILURE() << line;
      continue;
    }
    ++maps;
    std::istringstream f(line.substr(6));
    std::string name;
    int starts = 0, start_labels = 0, goals = 0, goal_labels = 0, labels = 0;
    f >> name >> starts >> start_labels >> goals >> goal_labels >> labels;
    EXPECT_EQ(start_labels, starts) << name << ": every start is labelled";
    EXPECT_EQ(goal_labels, goals) << name << ": every goal is labelled";
    EXPECT_GE(labels, starts + goals) << name;
  }
  EXPECT_EQ(maps, static_cast<int>(files.size()));
}

}  // namespace
}  // namespace deixis::test
