#include "support/test_paths.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace deixis::test {

namespace fs = std::filesystem;

std::string source_dir() { return DEIXIS_SOURCE_DIR; }
std::string source_path(const std::string& rel) { return source_dir() + "/" + rel; }
std::string deixis_binary() { return DEIXIS_BINARY; }

namespace {
struct TempDirs {
  std::vector<std::string> dirs;
  ~TempDirs() {
    if (std::getenv("DEIXIS_KEEP_TEST_FILES")) return;
    for (const auto& d : dirs) {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};
TempDirs& temp_dirs() {
  static TempDirs t;
  return t;
}
}  // namespace

std::string temp_dir(const std::string& tag) {
  std::string templ = (fs::temp_directory_path() / ("deixis-" + tag + "-XXXXXX")).string();
  char* d = mkdtemp(templ.data());
  if (!d) throw std::runtime_error("mkdtemp failed");
  temp_dirs().dirs.push_back(d);
  return d;
}

std::string write_temp_file(const std::string& dir, const std::string& name, const std::string& content) {
  const std::string p = dir + "/" + name;
  std::ofstream o(p, std::ios::binary);
  o << content;
  return p;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> folder_listing(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec))
    out.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

RunResult run_deixis(const std::vector<std::string>& args, const std::string& cwd) {
  const std::string dir = temp_dir("run");
  const std::string out_path = dir + "/out", err_path = dir + "/err";
  const pid_t pid = fork();
  if (pid == 0) {
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
    const int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    const int in = open("/dev/null", O_RDONLY);
    dup2(in, 0);
    std::vector<char*> argv;
    std::string bin = deixis_binary();
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  RunResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

Child spawn_deixis(const std::vector<std::string>& args, const ChildOptions& opt) {
  const std::string dir = temp_dir("child");
  Child c;
  c.out_path = dir + "/out";
  c.err_path = dir + "/err";
  c.pid = fork();
  if (c.pid == 0) {
    for (const char* k : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE",
                          "JOB_COMPLETION_INDEX", "DEIXIS_SHARD_COUNT", "DEIXIS_TEST_THROW_TASK",
                          "DEIXIS_TEST_CRASH_TASK", "DEIXIS_TEST_TASK_DELAY_MS"})
      unsetenv(k);
    for (const auto& [k, v] : opt.env) setenv(k.c_str(), v.c_str(), 1);
    if (!opt.cwd.empty() && chdir(opt.cwd.c_str()) != 0) _exit(127);
    const int o = open(c.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(c.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(o, 1), dup2(e, 2), dup2(in, 0);
    if (opt.max_file_bytes > 0) {
      signal(SIGXFSZ, SIG_IGN);  // kept across exec: write() then fails with EFBIG instead of killing
      const rlimit lim{opt.max_file_bytes, opt.max_file_bytes};
      if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(126);
    }
    std::vector<std::string> copy = args;
    std::string bin = deixis_binary();
    std::vector<char*> argv{bin.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return c;
}

RunResult wait_deixis(const Child& c) {
  int status = 0;
  while (waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  RunResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_file(c.out_path);
  r.err = read_file(c.err_path);
  return r;
}

RunResult run_deixis_with(const std::vector<std::string>& args, const ChildOptions& opt) {
  return wait_deixis(spawn_deixis(args, opt));
}

}  // namespace deixis::test
