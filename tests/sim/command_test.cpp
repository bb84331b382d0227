// The commands' text form: one grammar for the CLI list and the CSV cell.
#include <gtest/gtest.h>

#include "deixis/sim/command.hpp"

namespace deixis::sim {
namespace {

const std::vector<Command> kPlan{{"approach", {"tv"}}, {"go_between", {"jamb_l", "jamb_r"}}, {"pass_left", {"sofa"}}};

TEST(CommandText, OneCommand) {
  EXPECT_EQ(to_string(kPlan[0]), "approach:tv");
  EXPECT_EQ(to_string(kPlan[1]), "go_between:jamb_l+jamb_r");
}

TEST(CommandText, ListsRoundTripWithEitherSeparator) {
  EXPECT_EQ(to_string(kPlan), "approach:tv,go_between:jamb_l+jamb_r,pass_left:sofa");
  EXPECT_EQ(to_string(kPlan, kCsvCommandSeparator), "approach:tv;go_between:jamb_l+jamb_r;pass_left:sofa");
  for (const char sep : {kCommandListSeparator, kCsvCommandSeparator}) {
    std::string err;
    const auto back = parse_commands(to_string(kPlan, sep), &err, sep);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(*back, kPlan);
  }
  EXPECT_EQ(to_string(std::vector<Command>{}), "");
}

TEST(CommandText, BadSyntaxSaysWhy) {
  std::string err;
  EXPECT_FALSE(parse_command("approach", &err));
  EXPECT_NE(err.find("PRIMITIVE:LANDMARK"), std::string::npos) << err;
  EXPECT_FALSE(parse_command("go_between:a++b", &err));
  EXPECT_NE(err.find("empty landmark"), std::string::npos) << err;
}

}  // namespace
}  // namespace deixis::sim
