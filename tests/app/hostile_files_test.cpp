// Inputs that are not regular files are refused at once, through the real
// binary: /dev/zero would never end and a FIFO would block its reader.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis {
namespace {

// Runs deixis; a run still going after `limit` is killed and reported as hung
// (a guard against a blocked reader, not a speed check).
test::RunResult run_or_kill(const std::vector<std::string>& args, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto c = test::spawn_deixis(args);
  const auto until = std::chrono::steady_clock::now() + limit;
  for (;;) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == c.pid) break;
    if (std::chrono::steady_clock::now() > until) {
      kill(c.pid, SIGKILL);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return test::wait_deixis(c);
}

TEST(HostileFiles, DevicesAndFifosAreRefusedAtOnce) {
  const auto dir = test::temp_dir("hostile-files");
  const std::string fifo = dir + "/pipe.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string says;
  };
  for (const auto& c : std::vector<Case>{
           {{"validate", "/dev/zero"}, 1, "/dev/zero:1:1: $: is a character device, not a regular file"},
           {{"validate", fifo}, 1, "pipe.yaml:1:1: $: is a FIFO (named pipe), not a regular file"},
           {{"run", fifo, "--db", dir + "/r.db"}, 1, "is a FIFO (named pipe), not a regular file"},
           {{"report", fifo, "--out", dir + "/rep"}, 1, "is a FIFO (named pipe), not a regular file"},
           {{"compare", fifo, fifo}, 2, "is a FIFO (named pipe), not a regular file"},
           {{"compare", "/dev/zero", "/dev/zero"}, 2, "is a character device, not a regular file"}}) {
    const auto r = run_or_kill(c.args);
    EXPECT_EQ(r.signal, 0) << c.args[0] << " " << c.args[1] << ": hung and was killed";
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args[0] << " " << c.args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args[0] << " " << c.args[1] << ": " << r.err;
  }
  EXPECT_FALSE(test::folder_listing(dir).empty());  // only the FIFO: nothing was written
  for (const auto& f : test::folder_listing(dir)) EXPECT_EQ(f, "pipe.yaml");
}

}  // namespace
}  // namespace deixis
