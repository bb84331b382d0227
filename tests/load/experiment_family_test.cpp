// Experiments that name families instead of files: entries expand to one
// environment per seed, each recorded (family, seed, parameters, version) in
// the config, with the file hash of the text `deixis generate` writes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "deixis/common/hash.hpp"
#include "deixis/experiment/tasks.hpp"
#include "deixis/generate/generate.hpp"
#include "deixis/load/environment_writer.hpp"
#include "deixis/load/experiment_file.hpp"
#include "support/test_paths.hpp"

namespace deixis::load {
namespace {

ExperimentOptions checkout() {
  ExperimentOptions opt;
  opt.catalog_dir = test::source_path("catalog");
  opt.environments_dir = test::source_path("environments");
  return opt;
}

std::string all(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d) s += x.str() + "\n";
  return s;
}

ExperimentCheck check(const std::string& envs) {
  return check_experiment_text("name: fam\nenvironments:\n" + envs + "primitive_sets: [approach_only]\nrepetitions: 1\n",
                               "fam.yaml", checkout());
}

TEST(ExperimentFamilies, RangesListsAndFormatsExpand) {
  const auto c = check("  - {family: maze, seeds: [3, 5], params: {rows: 3, cols: 3}}\n"
                       "  - {family: rocks, seed_list: [9, 2], params: {rocks: 5}}\n"
                       "  - {family: office, seeds: 4}\n"
                       "  - {family: maze, seeds: 1, params: {rows: 3, cols: 3}, format: movingai, cell_size_m: 0.2}\n");
  ASSERT_TRUE(c.spec) << all(c.problems);
  const auto& s = *c.spec;
  ASSERT_EQ(s.environments.size(), 3u + 2 + 1 + 1);
  ASSERT_EQ(s.generated.size(), s.environments.size());
  std::vector<std::uint64_t> seeds;
  for (const auto& g : s.generated) seeds.push_back(g.seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{3, 4, 5, 9, 2, 4, 1}));
  EXPECT_EQ(s.environments[6].name.substr(s.environments[6].name.size() - 9), "_movingai");
  EXPECT_EQ(s.generated[6].format, "movingai");
  EXPECT_DOUBLE_EQ(s.generated[6].cell_m, 0.2);
  EXPECT_EQ(s.environments[5].name, "office_4");
  EXPECT_TRUE(s.environments[5].source_file.empty());
}

TEST(ExperimentFamilies, TheIdentityIsRecordedAndMatchesTheGeneratedFile) {
  const auto c = check("  - {family: office, seeds: [0, 1], params: {rooms_per_side: 2}}\n");
  ASSERT_TRUE(c.spec) << all(c.problems);
  const auto& s = *c.spec;
  // The environment is the file `deixis generate office --seed 1 --param rooms_per_side=2` writes, byte for byte.
  const auto g = generate::generate("office", 1, {{"rooms_per_side", 2}});
  const std::string text = environment_yaml(g.env, generate::header_lines(g));
  EXPECT_EQ(s.generated[1].yaml, text);
  EXPECT_EQ(s.environments[1].file_hash, hex64(stable_hash(text)));
  EXPECT_EQ(s.environments[1].name, g.env.name);
  const auto j = nlohmann::json::parse(experiment::config_json(s));
  const auto& rec = j.at("generated").at(g.env.name);
  EXPECT_EQ(rec.at("family"), "office");
  EXPECT_EQ(rec.at("seed"), 1);
  EXPECT_EQ(rec.at("version"), generate::find_family("office")->version);
  EXPECT_EQ(rec.at("params").at("rooms_per_side"), 2.0);
  EXPECT_EQ(rec.at("params").at("corridor_width_m"), 2.0);  // defaults too: a changed default changes the config
  EXPECT_EQ(j.at("environments").at(g.env.name), s.environments[1].file_hash);
  // Another parameter value is another environment, so other task ids.
  const auto d = check("  - {family: office, seeds: [0, 1], params: {rooms_per_side: 3}}\n");
  ASSERT_TRUE(d.spec);
  const auto pa = experiment::sweep_points(s), pb = experiment::sweep_points(*d.spec);
  EXPECT_NE(experiment::expand(s, pa)[0].id, experiment::expand(*d.spec, pb)[0].id);
  // Experiments of files only keep their config as it was: no "generated" key.
  const auto f = check_experiment_text("name: f\nenvironments: [living_room]\nprimitive_sets: [paper]\n", "f.yaml", checkout());
  ASSERT_TRUE(f.spec) << all(f.problems);
  EXPECT_FALSE(nlohmann::json::parse(experiment::config_json(*f.spec)).contains("generated"));
}

TEST(ExperimentFamilies, ProblemsAreLocated) {
  struct Case {
    std::string entry, path, words;
  };
  const std::vector<Case> cases = {
      {"  - {family: mazee, seeds: 1}\n", "$.environments[0].family", "did you mean 'maze'"},
      {"  - {family: maze, seeds: [5, 2]}\n", "$.environments[0].seeds", "A <= B"},
      {"  - {family: maze, seeds: [1, 2, 3]}\n", "$.environments[0].seeds", "seed_list"},
      {"  - {family: maze}\n", "$.environments[0]", "needs seeds"},
      {"  - {family: maze, seeds: 1, params: {rowz: 3}}\n", "$.environments[0].params.rowz", "did you mean 'rows'"},
      {"  - {family: maze, seeds: 1, params: {rows: 1000}}\n", "$.environments[0].params.rows", "within"},
      {"  - {family: maze, seeds: 1, format: tiff}\n", "$.environments[0].format", "movingai or ros"},
      {"  - {family: maze, seeds: 1, sedes: 3}\n", "$.environments[0].sedes", "unknown key"},
  };
  for (const auto& k : cases) {
    const auto c = check(k.entry);
    ASSERT_FALSE(c.spec) << k.entry;
    bool found = false;
    for (const auto& d : c.problems) found = found || (d.path == k.path && d.message.find(k.words) != std::string::npos);
    EXPECT_TRUE(found) << k.entry << all(c.problems);
    EXPECT_EQ(c.problems[0].line, 3) << k.entry << all(c.problems);
  }
}

}  // namespace
}  // namespace deixis::load
