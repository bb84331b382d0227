// The loader fuzzer's findings (docs/fuzzing.md) through the real binary:
// `deixis validate` on each input of tests/data/fuzz/ exits 1 with its one
// located problem, instead of crashing, hanging or exhausting memory.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

struct Finding {
  const char* file;    // under tests/data/fuzz/
  const char* where;   // the stderr line starts with FILE:LINE:COL: $:
  const char* words;   // and holds this
};

class FuzzFindingApp : public ::testing::TestWithParam<Finding> {};

TEST_P(FuzzFindingApp, ValidateExitsOneWithTheLocatedProblem) {
  const auto& f = GetParam();
  const std::string rel = std::string("tests/data/fuzz/") + f.file;
  // From the checkout: the experiment names bundled environments.
  const auto r = run_deixis({"validate", rel}, source_dir());
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string prefix = rel + ":" + f.where + ": $: ";
  const auto at = r.err.find(prefix);
  ASSERT_NE(at, std::string::npos) << "want a line starting with " << prefix << "\nstderr:\n" << r.err;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  EXPECT_NE(line.find(f.words), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, FuzzFindingApp,
    ::testing::Values(Finding{"stray_comma.yaml", "3:1", "malformed YAML: unexpected ','"},
                      Finding{"alias_cycle.yaml", "3:4", "an alias inside the node it names"},
                      Finding{"alias_laughs.yaml", "3:5", "aliases expand this file to more than 100000 nodes"},
                      Finding{"huge_sweep.yaml", "5:1", "expands to 2160000 tasks"}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace deixis::test
