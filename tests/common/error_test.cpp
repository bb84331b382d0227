// Library errors carry a kind; the CLI maps kinds to exit codes (app/main.cpp).
#include <gtest/gtest.h>

#include "deixis/common/error.hpp"

namespace deixis {
namespace {

TEST(Error, CarriesItsKindAndMessage) {
  try {
    throw contract_violation("radius must be > 0");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::contract_violation);
    EXPECT_STREQ(e.what(), "radius must be > 0");
  }
  EXPECT_EQ(bad_input("x").kind(), ErrorKind::bad_input);
  EXPECT_EQ(to_string(ErrorKind::io), "input/output");
}

TEST(Error, IsNotAnInvalidArgument) {
  // main.cpp once sent every std::invalid_argument to exit 2 (usage).
  EXPECT_THROW(throw contract_violation("x"), std::runtime_error);
  bool caught_as_invalid_argument = false;
  try {
    throw contract_violation("x");
  } catch (const std::invalid_argument&) {
    caught_as_invalid_argument = true;
  } catch (const std::exception&) {
  }
  EXPECT_FALSE(caught_as_invalid_argument);
}

}  // namespace
}  // namespace deixis
