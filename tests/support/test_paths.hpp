#pragma once
// Paths and helpers shared by the test suites.
#include <string>
#include <vector>

namespace deixis::test {

std::string source_dir();                        // the checkout
std::string source_path(const std::string& rel); // source_dir() + "/" + rel
std::string deixis_binary();                     // the built CLI
// A fresh empty folder under the system temp dir, removed at process exit.
std::string temp_dir(const std::string& tag);
std::string write_temp_file(const std::string& dir, const std::string& name, const std::string& content);
std::string read_file(const std::string& path);

struct RunResult {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string out, err;
};
// Runs the deixis binary with args (no shell), capturing stdout and stderr.
RunResult run_deixis(const std::vector<std::string>& args, const std::string& cwd = "");

}  // namespace deixis::test
