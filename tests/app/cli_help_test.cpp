// A CLI that helps (issue 16): the catalog found from any folder, bare
// environment names, did-you-mean for every name, unknown options named,
// `deixis info`, plurals, and `run` naming the configuration keys that differ.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

const std::string kEnvName = "crisman1993_open_field";
std::string env_file() { return source_path("environments/" + kEnvName + ".yaml"); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliHelp, CommandsWorkFromAnyFolder) {
  const auto dir = temp_dir("cli_anywhere");
  // The catalog is found above the environment file.
  auto r = run_deixis({"plan", "--env", env_file(), "--start", "origin", "--goal", "at_target", "--set", "approach_only",
                       "--noise", "off"},
                      dir);
  EXPECT_NE(r.exit_code, 2) << r.err;
  EXPECT_FALSE(has(r.err, "no such file")) << r.err;
  // A bare name, with the catalog named by DEIXIS_CATALOG.
  ChildOptions o = in_dir(dir);
  o.env["DEIXIS_CATALOG"] = source_path("catalog");
  r = run_deixis_with({"episode", "--env", kEnvName, "--start", "origin", "--commands", "approach:target", "--noise",
                       "off"},
                      o);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "success")) << r.out;
  // An experiment from another folder: catalog and environment globs beside it.
  r = run_deixis({"run", source_path("experiments/smoke.yaml"), "--dry-run"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "(1 sweep point)")) << r.out;  // plural right
  r = run_deixis({"run", source_path("experiments/catalog.yaml"), "--dry-run"}, dir);  // globs: environments/*.yaml
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"validate", source_path("experiments/catalog.yaml")}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Without a catalog in reach a bare name says what to do.
  r = run_deixis({"info", kEnvName}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "DEIXIS_CATALOG")) << r.err;
}

// An installed layout (<prefix>/bin/deixis, <prefix>/share/deixis/{catalog,environments}):
// bare names work from any folder without a checkout in reach.
TEST(CliHelp, TheInstalledShareFolderIsFound) {
  namespace fs = std::filesystem;
  const auto prefix = temp_dir("cli_prefix");
  fs::create_directories(prefix + "/bin");
  fs::create_directories(prefix + "/share/deixis");
  fs::copy_file(deixis_binary(), prefix + "/bin/deixis");
  fs::permissions(prefix + "/bin/deixis", fs::perms::owner_all, fs::perm_options::add);
  for (const char* d : {"catalog", "environments"})
    fs::copy(source_path(d), prefix + "/share/deixis/" + d, fs::copy_options::recursive);
  const auto elsewhere = temp_dir("cli_elsewhere");
  // The copy, not the built binary (run_deixis runs that one).
  const std::string cmd = "cd '" + elsewhere + "' && '" + prefix + "/bin/deixis' info " + kEnvName + " > out.txt 2> err.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(elsewhere + "/err.txt");
  EXPECT_TRUE(has(read_file(elsewhere + "/out.txt"), "origin at (")) << read_file(elsewhere + "/out.txt");
  EXPECT_TRUE(has(read_file(elsewhere + "/out.txt"), prefix + "/share/deixis/environments/")) << read_file(elsewhere + "/out.txt");
}

TEST(CliHelp, UnknownNamesGetAHint) {
  auto r = run_deixis({"plan", "--env", kEnvName, "--strat", "origin", "--goal", "at_target"}, source_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "unknown option --strat")) << r.err;
  EXPECT_TRUE(has(r.err, "did you mean '--start'")) << r.err;
  EXPECT_FALSE(has(r.err, "is required")) << r.err;
  r = run_deixis({"plan", "--env", kEnvName, "--start", "orign", "--goal", "at_target"}, source_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "no start named 'orign' (did you mean 'origin'?)")) << r.err;
  r = run_deixis({"plan", "--env", kEnvName, "--start", "origin", "--goal", "at_targte"}, source_dir());
  EXPECT_TRUE(has(r.err, "did you mean 'at_target'")) << r.err;
  r = run_deixis({"plan", "--env", kEnvName, "--start", "origin", "--goal", "at_target", "--set", "papr"}, source_dir());
  EXPECT_TRUE(has(r.err, "did you mean 'paper'")) << r.err;
  r = run_deixis({"episode", "--env", kEnvName, "--start", "origin", "--commands", "approach:targt"}, source_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "unknown landmark 'targt'")) << r.err;
  EXPECT_TRUE(has(r.err, "(did you mean 'target'?)")) << r.err;
  r = run_deixis({"episode", "--env", "crisman1993_open_fild", "--start", "origin", "--commands", "approach:target"},
                 source_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "did you mean 'crisman1993_open_field'")) << r.err;
}

TEST(CliHelp, InfoListsStartsGoalsLandmarksAndWalls) {
  const auto r = run_deixis({"info", kEnvName}, source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"starts (", "origin at (", "goals (", "at_target at (", "landmarks (", "target", "sees",
                           "seen from starts:", "walls:"})
    EXPECT_TRUE(has(r.out, part)) << part << "\n" << r.out;
}

TEST(CliHelp, RunNamesTheConfigurationKeysThatDiffer) {
  const auto dir = temp_dir("cli_config");
  const std::string db = dir + "/s.db";
  auto r = run_deixis({"run", "experiments/smoke.yaml", "--db", db, "--threads", "2", "--progress", "none"},
                      source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_deixis({"run", "experiments/smoke.yaml", "--db", db, "--progress", "none", "--param",
                  "robot.max_speed=2"},
                 source_dir());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "differing keys")) << r.err;
  EXPECT_TRUE(has(r.err, "robot.max_speed")) << r.err;
}

TEST(CliHelp, EpisodeSvgHasALegendAndTheOutcome) {
  const auto dir = temp_dir("cli_svg");
  const auto r = run_deixis({"episode", "--env", kEnvName, "--start", "origin", "--commands", "approach:target",
                             "--noise", "off", "--svg", dir + "/p.svg"},
                            source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto svg = read_file(dir + "/p.svg");
  EXPECT_TRUE(has(svg, "class=\"legend\"")) << svg;
  EXPECT_TRUE(has(svg, "class=\"outcome\"")) << svg;
  EXPECT_TRUE(has(svg, ">success: reached")) << svg;
  for (const char* key : {">start<", ">goal<", ">landmark<", ">path<", ">command start<"}) EXPECT_TRUE(has(svg, key)) << key;
  EXPECT_FALSE(has(svg, "class=\"failure-point\""));
  // A failure: its outcome, and a cross where it failed (the path's end).
  const auto f = run_deixis({"episode", "--env", "living_room", "--start", "hallway", "--commands", "approach:tv_screen",
                             "--svg", dir + "/f.svg"},
                            source_dir());
  ASSERT_EQ(f.exit_code, 1) << f.err;
  const auto fsvg = read_file(dir + "/f.svg");
  EXPECT_TRUE(has(fsvg, ">failure: target_lost")) << fsvg;
  EXPECT_TRUE(has(fsvg, "class=\"failure-point\"")) << fsvg;
  EXPECT_TRUE(has(fsvg, ">failure point<")) << fsvg;
}

// plan --json's words agree with its numbers: a set that adopts a subset's
// plan says so, and the figures it names are its own search's (the JSON's).
TEST(CliHelp, PlanJsonTextAgreesWithItsNumbers) {
  const auto r = run_deixis({"plan", "--env", "office_suite", "--start", "entrance", "--goal", "meeting_room", "--set",
                             "full", "--json"},
                            source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::string detail = j["detail"];
  const auto at = detail.find(" after ");
  ASSERT_NE(at, std::string::npos) << detail;
  EXPECT_EQ(std::stoull(detail.substr(at + 7)), j["expansions"].get<std::uint64_t>()) << detail;
  const std::string from = j["chosen_from"];
  if (!from.empty()) EXPECT_TRUE(has(detail, "(the plan of subset " + from + ")")) << detail;
}

// plan --json counts the states whose commands the candidate cap cut, and a
// no_plan's words say so only then: the barrier room has 3 landmarks; with 68
// more along its west and south walls (none of which sees past the barrier)
// every state offers more than 40 approaches.
TEST(CliHelp, PlanJsonCountsTheStatesTheCandidateCapCut) {
  const auto plain = run_deixis({"plan", "--env", "tests/data/plan/barrier.yaml", "--start", "west", "--goal", "behind",
                                 "--set", "approach_only", "--json"},
                                source_dir());
  ASSERT_EQ(plain.exit_code, 1) << plain.err;  // no plan
  const auto p = nlohmann::json::parse(plain.out);
  EXPECT_EQ(p["status"], "no_plan");
  EXPECT_EQ(p["capped_states"], 0);
  EXPECT_FALSE(has(p["detail"].get<std::string>(), "max_candidates")) << p["detail"];

  std::string text = read_file(source_dir() + "/tests/data/plan/barrier.yaml");
  std::string extra;
  for (int i = 1; i < 30; ++i)
    extra += "  - {id: south_" + std::to_string(i) + ", at: [" + std::to_string(0.2 * i) + ", 0], facing: 90}\n";
  for (int i = 1; i < 40; ++i)
    extra += "  - {id: west_" + std::to_string(i) + ", at: [0, " + std::to_string(0.2 * i) + "], facing: 0}\n";
  const auto at = text.find("landmarks:\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 11, extra);
  const std::string file = temp_dir("cli_capped") + "/crowded.yaml";
  std::ofstream(file) << text;
  const auto crowded = run_deixis({"plan", "--env", file, "--start", "west", "--goal", "behind", "--set", "approach_only",
                                   "--json"},
                                  source_dir());
  ASSERT_EQ(crowded.exit_code, 1) << crowded.err;
  const auto c = nlohmann::json::parse(crowded.out);
  ASSERT_EQ(c["status"], "no_plan") << c["detail"];
  const auto capped = c["capped_states"].get<std::uint64_t>();
  const auto expanded = c["expansions"].get<std::uint64_t>();
  EXPECT_GE(capped, 1u);
  EXPECT_LE(capped, expanded);
  EXPECT_TRUE(has(c["detail"].get<std::string>(), "at " + std::to_string(capped) + " of the " + std::to_string(expanded) +
                                                      " states expanded more commands were in sight than "
                                                      "planner.max_candidates (40)"))
      << c["detail"];
}

}  // namespace
}  // namespace deixis::test
