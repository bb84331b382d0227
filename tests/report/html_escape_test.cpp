// Escaping for HTML text, attributes and inline JSON.
#include "html_escape.hpp"

#include <gtest/gtest.h>

namespace deixis::report {
namespace {

TEST(HtmlEscape, TextAndAttributes) {
  EXPECT_EQ(html_escape("<script>alert(1)</script>"), "&lt;script&gt;alert(1)&lt;/script&gt;");
  EXPECT_EQ(html_escape("a & \"b\" 'c'"), "a &amp; &quot;b&quot; &#39;c&#39;");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(JsonForScript, CannotCloseTheBlockAndReadsBack) {
  const std::string hostile = "</script><script>alert(1)</script> & <!-- \xE2\x80\xA8 \xE2\x80\xA9 end";
  const nlohmann::json j = {{"label", hostile}, {"list", {hostile, 1.5}}};
  const std::string out = json_for_script(j);
  EXPECT_EQ(out.find('<'), std::string::npos) << out;
  EXPECT_EQ(out.find('>'), std::string::npos) << out;
  EXPECT_EQ(out.find('&'), std::string::npos) << out;
  EXPECT_EQ(out.find("\xE2\x80\xA8"), std::string::npos);
  EXPECT_EQ(out.find("\xE2\x80\xA9"), std::string::npos);
  EXPECT_NE(out.find("\\u003c/script\\u003e"), std::string::npos);
  EXPECT_NE(out.find("\\u2028"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(out), j);
}

TEST(JsonForScript, InvalidUtf8IsReplacedNotFatal) {
  const nlohmann::json j = {{"label", std::string("bad \xFF byte")}};
  const std::string out = json_for_script(j);
  EXPECT_NE(out.find("bad "), std::string::npos);
  EXPECT_NO_THROW({
    const auto parsed = nlohmann::json::parse(out);
    EXPECT_TRUE(parsed.is_object() || parsed.is_array() || parsed.is_string());
  });
}

}  // namespace
}  // namespace deixis::report
