#pragma once
// RFC 4180 reader for tests: what deixis writes must read back field for
// field (quoted fields may hold commas, quotes and newlines). A malformed
// text is a test failure, reported where it was read.
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace deixis::test {

inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field), field.clear();
    } else if (c == '\n') {
      row.push_back(field), field.clear();
      rows.push_back(row), row.clear();
    } else {
      field += c;
    }
  }
  EXPECT_FALSE(quoted) << "unterminated quote";
  EXPECT_TRUE(text.empty() || text.back() == '\n') << "last row without a newline";
  return rows;
}

}  // namespace deixis::test
