// Every bundled YAML file loads and validates: environments/, catalog/, experiments/.
#include <gtest/gtest.h>

#include <filesystem>

#include "deixis/load/any_file.hpp"
#include "support/test_paths.hpp"

namespace deixis {
namespace {

std::vector<std::string> yaml_files(const std::string& rel) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_path(rel)))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_all_valid(const std::string& rel, load::FileKind kind, size_t at_least) {
  const auto files = yaml_files(rel);
  ASSERT_GE(files.size(), at_least) << "too few YAML files under " << rel;
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    // Experiments name environments and the catalog relative to the checkout.
    const auto c = load::check_any_file(f, test::source_path("catalog"), test::source_path("environments"));
    EXPECT_EQ(c.kind, kind);
    EXPECT_TRUE(c.ok) << join_lines(c.problems);
  }
}

TEST(CatalogFiles, EveryEnvironmentIsValid) { expect_all_valid("environments", load::FileKind::environment, 8); }
TEST(CatalogFiles, EveryRobotIsValid) { expect_all_valid("catalog/robots", load::FileKind::robot, 1); }
TEST(CatalogFiles, ThePrimitiveCatalogIsValid) {
  const auto c = load::check_any_file(test::source_path("catalog/primitives.yaml"));
  EXPECT_EQ(c.kind, load::FileKind::primitive_catalog);
  EXPECT_TRUE(c.ok) << join_lines(c.problems);
}
TEST(CatalogFiles, EveryExperimentIsValid) {
  // Experiments list environments relative to the checkout (environments/*.yaml).
  std::filesystem::current_path(test::source_dir());
  expect_all_valid("experiments", load::FileKind::experiment, 2);
}

}  // namespace
}  // namespace deixis
