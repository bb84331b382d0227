// `deixis episode` through the real binary: the JSON contract, the trace CSV,
// the SVG, --param, --seed/--noise, and clear errors (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

const std::string kEnv = "environments/crisman1993_open_field.yaml";

RunResult episode(std::vector<std::string> extra) {
  std::vector<std::string> args = {"episode", "--env", kEnv, "--start", "origin", "--commands", "approach:target"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_deixis(args, source_dir());
}

nlohmann::json json_of(const RunResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out << r.err;
    return {};
  }
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(EpisodeApp, JsonContract) {
  const auto r = episode({"--goal", "at_target", "--noise", "off", "--json"});
  const auto j = json_of(r);
  ASSERT_TRUE(j.is_object()) << r.err;
  for (const char* k : {"success", "reason", "commands", "sim_time_s", "path_length_m", "min_clearance_m"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["success"].is_boolean());
  EXPECT_TRUE(j["reason"].is_string());
  ASSERT_TRUE(j["commands"].is_array());
  ASSERT_EQ(j["commands"].size(), 1u);
  EXPECT_EQ(j["commands"][0]["primitive"], "approach");
  EXPECT_EQ(j["commands"][0]["landmark"], "target");
  EXPECT_GT(j["sim_time_s"].get<double>(), 3.0);
  EXPECT_GT(j["path_length_m"].get<double>(), 11.0);
  EXPECT_GT(j["min_clearance_m"].get<double>(), 0.0);
  // Exit status follows success.
  EXPECT_EQ(r.exit_code, j["success"].get<bool>() ? 0 : 1) << r.err;
  if (j["success"].get<bool>()) {
    EXPECT_EQ(j["reason"], "reached");
  }
}

TEST(EpisodeApp, FailureReasonAndExitOne) {
  // The red flag goal is far from where approaching the target ends.
  const auto r = episode({"--goal", "red_flag", "--noise", "off", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["reason"], "missed_goal");
}

TEST(EpisodeApp, SeveralCommandsListed) {
  const auto r = run_deixis({"episode", "--env", kEnv, "--start", "origin", "--commands",
                             "approach:red_flag,approach:weather_mast", "--noise", "off", "--json"},
                            source_dir());
  const auto j = json_of(r);
  ASSERT_EQ(j["commands"].size(), 2u) << r.out << r.err;
  EXPECT_EQ(j["commands"][0]["landmark"], "red_flag");
  EXPECT_EQ(j["commands"][1]["primitive"], "approach");
  EXPECT_EQ(j["commands"][1]["landmark"], "weather_mast");
}

TEST(EpisodeApp, TraceCsvColumnsAndUnits) {
  const auto dir = temp_dir("episode-trace");
  const auto r = episode({"--noise", "off", "--trace", dir + "/t.csv", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(dir + "/t.csv");
  ASSERT_GT(rows.size(), 30u);
  const std::vector<std::string> want = {"t",     "x",           "y",           "heading_deg", "head_pan_deg",
                                         "cam_left_deg", "cam_right_deg", "speed", "command_index"};
  ASSERT_GE(rows[0].size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(rows[0][i], want[i]) << i;
  const auto j = json_of(r);
  double max_heading = 0, max_speed = 0, prev_t = -1;
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << i;
    const double t = std::stod(rows[i][0]);
    if (i > 1) {
      EXPECT_NEAR(t - prev_t, 0.1, 1e-6);  // one row per control period
    }
    prev_t = t;
    max_heading = std::max(max_heading, std::abs(std::stod(rows[i][3])));
    max_speed = std::max(max_speed, std::stod(rows[i][7]));
    EXPECT_EQ(rows[i][8], "0");
  }
  EXPECT_EQ(std::stod(rows[1][1]), 0.0);  // starts at the origin
  EXPECT_GT(max_heading, 20.0);           // degrees, not radians: it turns toward the 35 deg target
  EXPECT_LE(max_speed, 3.0 + 1e-9);
  EXPECT_NEAR(prev_t, j["sim_time_s"].get<double>(), 1e-3);
}

TEST(EpisodeApp, SvgWithThePath) {
  const auto dir = temp_dir("episode-svg");
  const auto r = episode({"--noise", "off", "--svg", dir + "/p.svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto svg = read_file(dir + "/p.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("class=\"path\""), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("approach:target"), std::string::npos);  // where the command began
  EXPECT_NE(svg.find("obstacle_1"), std::string::npos);
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);
}

TEST(EpisodeApp, ParamChangesBehaviour) {
  const auto base = json_of(episode({"--noise", "off", "--json"}));
  const auto slow = json_of(episode({"--noise", "off", "--json", "--param", "robot.max_speed=1"}));
  EXPECT_GT(slow["sim_time_s"].get<double>(), base["sim_time_s"].get<double>() + 3);
  // A primitive parameter: stop 2 m short instead of 1 m.
  const auto far = json_of(episode({"--noise", "off", "--json", "--param", "primitives.approach.stop_distance_m=2"}));
  const double dx = far["final_pose"]["x"].get<double>() - 10, dy = far["final_pose"]["y"].get<double>() - 7;
  EXPECT_NEAR(std::hypot(dx, dy), 2.0, 0.2);
  // Repeatable, and the paper's joint paths work.
  const auto r = episode({"--noise", "off", "--json", "--param", "robot.joints.head_pan.rate=5", "--param",
                          "robot.joints.base.rate=5"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(EpisodeApp, SeedAndNoise) {
  const auto dir = temp_dir("episode-seed");
  auto trace = [&](std::vector<std::string> extra, const std::string& name) {
    extra.insert(extra.end(), {"--trace", dir + "/" + name});
    EXPECT_LE(episode(extra).exit_code, 1);
    return read_file(dir + "/" + name);
  };
  const auto a = trace({"--seed", "7"}, "a.csv"), b = trace({"--seed", "7"}, "b.csv"), c = trace({"--seed", "8"}, "c.csv");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(trace({"--noise", "off", "--seed", "1"}, "d.csv"), trace({"--noise", "off", "--seed", "2"}, "e.csv"));
}

TEST(EpisodeApp, BadCommandsExitTwoWithAClearMessage) {
  struct Bad {
    std::string commands, says;
  };
  for (const auto& b : std::vector<Bad>{{"approach", "not PRIMITIVE:LANDMARK"},
                                        {"approach:target,", "not PRIMITIVE:LANDMARK"},
                                        {"fly:target", "unknown primitive 'fly'"},
                                        {"approach:nowhere", "unknown landmark 'nowhere'"},
                                        {"go_between:target", "takes 2 landmarks"}}) {
    SCOPED_TRACE(b.commands);
    const auto r = run_deixis({"episode", "--env", kEnv, "--start", "origin", "--commands", b.commands}, source_dir());
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(b.says), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // no partial result
  }
}

TEST(EpisodeApp, BadStartGoalOrParamExitTwo) {
  const auto s = run_deixis({"episode", "--env", kEnv, "--start", "nowhere", "--commands", "approach:target"},
                            source_dir());
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("no start named 'nowhere'"), std::string::npos) << s.err;
  const auto g = episode({"--goal", "nowhere"});
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.err.find("no goal named 'nowhere'"), std::string::npos) << g.err;
  const auto p = episode({"--param", "robot.joints.neck.rate=3"});
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("robot.joints.neck.rate"), std::string::npos) << p.err;
  const auto n = episode({"--noise", "maybe"});
  EXPECT_EQ(n.exit_code, 2);
}

}  // namespace
}  // namespace deixis::test
