#pragma once
// Paths and helpers shared by the test suites.
#include <sys/types.h>

#include <cstdint>
#include <map>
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
// Every path under dir, relative to it, sorted (empty when dir is missing).
std::vector<std::string> folder_listing(const std::string& dir);

struct RunResult {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string out, err;
};
// Runs the deixis binary with args (no shell), capturing stdout and stderr.
RunResult run_deixis(const std::vector<std::string>& args, const std::string& cwd = "");

// A deixis child with more control: environment, working folder, a file size limit.
struct ChildOptions {
  std::string cwd;                          // "" = the test's
  std::map<std::string, std::string> env;   // set in the child (cluster and DEIXIS_TEST_* variables are cleared first)
  std::uint64_t max_file_bytes = 0;         // RLIMIT_FSIZE in the child, 0 = none; SIGXFSZ is ignored, so a write
                                            // past it fails with EFBIG as on a full disk
};
inline ChildOptions in_dir(const std::string& cwd) {
  ChildOptions o;
  o.cwd = cwd;
  return o;
}
struct Child {
  pid_t pid = -1;
  std::string out_path, err_path;
};
Child spawn_deixis(const std::vector<std::string>& args, const ChildOptions& opt = {});
RunResult wait_deixis(const Child& c);  // waits as long as it takes
RunResult run_deixis_with(const std::vector<std::string>& args, const ChildOptions& opt);

}  // namespace deixis::test
