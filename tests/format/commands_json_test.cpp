// The commands' JSON form: the bytes the store keeps, and reading them back.
#include <gtest/gtest.h>

#include "deixis/format/commands_json.hpp"

namespace deixis::format {
namespace {

const std::vector<sim::Command> kPlan{{"approach", {"tv"}}, {"go_between", {"jamb_l", "jamb_r"}}};

TEST(CommandsJson, StoredBytesArePinned) {
  // plan_commands in existing databases: a change here breaks compare and report over them.
  EXPECT_EQ(commands_json(kPlan),
            R"([{"landmark":"tv","primitive":"approach"},)"
            R"({"landmark":"jamb_l","landmarks":["jamb_l","jamb_r"],"primitive":"go_between"}])");
  EXPECT_EQ(commands_json({}), "[]");
}

TEST(CommandsJson, RoundTrip) {
  std::string err;
  const auto back = parse_commands_json(commands_json(kPlan), &err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(*back, kPlan);
  EXPECT_EQ(commands_from_json(to_json(kPlan)), kPlan);
}

TEST(CommandsJson, ReadsTheTextFormAndEmptyLandmark) {
  const auto cmds = parse_commands_json(R"(["approach:tv", {"primitive":"face","landmark":""}])");
  ASSERT_TRUE(cmds);
  EXPECT_EQ(*cmds, (std::vector<sim::Command>{{"approach", {"tv"}}, {"face", {}}}));
}

TEST(CommandsJson, RejectsWhatIsNotCommands) {
  std::string err;
  EXPECT_FALSE(parse_commands_json("approach:tv", &err));
  EXPECT_FALSE(parse_commands_json(R"({"primitive":"approach"})", &err));
  EXPECT_FALSE(parse_commands_json(R"([{"landmark":"tv"}])", &err));
  EXPECT_NE(err.find("primitive"), std::string::npos) << err;
  EXPECT_FALSE(parse_commands_json(R"(["approach"])", &err));
}

}  // namespace
}  // namespace deixis::format
