// The paper's claims (Crisman 1993, 4.4-4.6) keep holding: the real simulator
// with the bundled profile, on the bundled fields, on the fields that
// `deixis reproduce` generates, and on fields generated here from a fixed
// seed (so the model is not tuned to one drawing). Deterministic, untimed.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "deixis/load/robot_file.hpp"
#include "deixis/paper/reproduce.hpp"
#include "support/test_paths.hpp"

namespace deixis::paper {
namespace {

// Verdicts as published in docs/paper-reproduction.md. A claim the model
// does not reproduce is listed false here and in the document; changing
// either way fails this test until the document is regenerated.
const std::map<std::string, bool> kExpected = {
    {"fig6.arrival", true},        {"fig6.smooth", true},      {"fig4.equal_opposite", true},
    {"fig5.head", true},           {"sonar.corners", true},    {"fig4.verged", true},
    {"fig7.intercept", true},      {"fig8.route", true},       {"fig9.route", true},      {"stability.ordered", true}, {"stability.equal", true},
    // The weakest: 20/50/10 (6 reversals) and 50/5/10 (8) against at most 3
    // for any ordered triple (docs/stability.md).
    {"stability.breaks_order", true},
};

void expect_verdicts(const Report& r) {
  ASSERT_EQ(r.claims.size(), kExpected.size());
  for (const auto& c : r.claims) {
    SCOPED_TRACE(c.id + ": " + c.measured);
    ASSERT_TRUE(kExpected.count(c.id));
    EXPECT_EQ(c.holds, kExpected.at(c.id));
  }
}

// A small deterministic generator (no library distribution: the same fields everywhere).
struct Lcg {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

TEST(PaperReproduction, EveryClaimOnTheBundledAndPublishedFields) {
  const auto r = reproduce(default_options(test::source_dir()));
  expect_verdicts(r);
  for (const auto& c : r.claims) std::printf("%-24s %s  %s\n", c.id.c_str(), c.holds ? "yes" : "NO ", c.measured.c_str());
}

TEST(PaperReproduction, TheDocumentIsUpToDate) {
  // docs/paper-reproduction.md is what `deixis reproduce` writes today.
  const auto r = reproduce(default_options(test::source_dir()));
  std::ifstream in(test::source_path("docs/paper-reproduction.md"));
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), markdown(r)) << "run: build/bin/deixis reproduce";
}

TEST(PaperReproduction, OnFieldsGeneratedHere) {
  // The Figure 6 kind: a target at (10, 7) and two low crates beside the line,
  // the first left of it (the initial turn swings the robot out to the
  // right), the second on either side (right of the line 1.0-1.2 m off: at 0.9 m some placements make it swerve).
  Options o;
  o.source_dir = test::source_dir();
  o.stability_grid = false;
  Lcg g{20260101};
  for (int i = 0; i < 3; ++i) {
    const int side2 = g.uniform(0, 1) < 0.5 ? 1 : -1;
    const std::vector<Crate> crates{{g.uniform(3.5, 5.5), g.uniform(0.5, 0.9), 1},
                                    {g.uniform(7.0, 9.0), side2 > 0 ? g.uniform(0.5, 0.9) : g.uniform(1.0, 1.2), side2}};
    const std::string name = fmt::format("generated_{}", i);
    o.figure6_fields.emplace_back(name, figure6_field_yaml(name, crates));
  }
  // Other scripted motions of the target: a straight run across, and a
  // counter-clockwise spiral shrinking toward the start.
  o.figure7_fields = {
      {"straight", moving_field_yaml("straight", 8, 8, "{type: polyline, path: [[14, 4]], speed: 0.8}")},
      {"spiral_in", moving_field_yaml("spiral_in", 11, 3, "{type: spiral, center: [8, 3], end: [6, 1], duration_s: 16, "
                                                          "direction: ccw}")}};
  const auto r = reproduce(o);
  for (const auto& c : r.claims) {
    SCOPED_TRACE(c.id + ": " + c.measured);
    EXPECT_TRUE(c.holds);
  }
  EXPECT_GE(r.claims.size(), 9u);
}

TEST(PaperReproduction, TheCornerSonarProfileKeepsInStep) {
  // experiments/paper/corner_sonar.yaml runs catalog/robots/crisman1993_corners.yaml:
  // the bundled profile but for the sonar model.
  const auto a = load::load_robot(test::source_path("catalog/robots/crisman1993.yaml"));
  const auto b = load::load_robot(test::source_path("catalog/robots/crisman1993_corners.yaml"));
  EXPECT_EQ(b.sonar.model, robot::SonarModel::corners);
  for (const auto& p : robot::params()) {
    SCOPED_TRACE(p.path);
    EXPECT_EQ(robot::get_param(a, p.path), robot::get_param(b, p.path));
  }
  EXPECT_EQ(a.joint_model, b.joint_model);
}

TEST(PaperReproduction, GeneratedFieldsAreValid) {
  for (const auto& [name, text] : default_options(test::source_dir()).figure6_fields) {
    SCOPED_TRACE(name);
    EXPECT_NE(text.find("occludes: false"), std::string::npos);
  }
  EXPECT_EQ(reversals({0, 1, 2, 1, 0}, 0.5), 1);
  EXPECT_EQ(reversals({0, 0.2, 0, 0.2, 3}, 0.5), 0);
  EXPECT_DOUBLE_EQ(total_variation({0, 2, -1}), 5.0);
}

}  // namespace
}  // namespace deixis::paper
