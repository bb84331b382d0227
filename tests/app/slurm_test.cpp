// The SLURM scale-out for real: a single-node cluster on localhost (munged with
// its own key and socket, slurmctld -D and slurmd -D with a generated
// slurm.conf, all in a temporary folder), scripts/slurm/submit of the smoke
// experiment as a 4-task array and the dependent merge job. The merged
// episodes.csv must equal a single-process run's, also after one array task
// was scancelled mid-run and resubmitted. The daemons are stopped by pid.
// Skips only when the slurm-wlm / munge binaries are absent.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "deixis/experiment/tasks.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/store/result_store.hpp"
#include "support/test_paths.hpp"

extern char** environ;

namespace deixis {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string find_program(const std::string& name) {
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/local/sbin";
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = path.find(':', start);
    const std::string dir = path.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

// Starts argv[0] with extra environment, output to `log`; returns its pid.
pid_t start(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
            const std::string& log, const std::string& cwd) {
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(fd, 1), dup2(fd, 2), dup2(in, 0);
    setpgid(0, 0);  // not in the test's process group: a stray signal stays out
    std::vector<std::string> copy = argv;
    std::vector<char*> args;
    for (auto& a : copy) args.push_back(a.data());
    args.push_back(nullptr);
    execve(args[0], args.data(), environ);
    _exit(127);
  }
  return pid;
}

struct Out {
  int exit_code = -1;
  std::string text;
};

class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "scontrol", "sinfo"}) {
      bins_[p] = find_program(p);
      if (bins_[p].empty())
        GTEST_SKIP() << "SLURM test skipped: '" << p
                     << "' is not installed (scripts/install-deps --with slurm installs slurm-wlm and munge)";
    }
    if (geteuid() != 0) GTEST_SKIP() << "SLURM test skipped: the single-node cluster runs its daemons as root";
    dir_ = test::temp_dir("slurm");
    for (const char* d : {"state", "spool", "log"}) fs::create_directories(dir_ + "/" + d);

    // munged: own key, socket, pid and seed files.
    {
      std::random_device rd;
      std::ofstream key(dir_ + "/munge.key", std::ios::binary);
      for (int i = 0; i < 1024; ++i) key.put(static_cast<char>(rd()));
    }
    chmod((dir_ + "/munge.key").c_str(), 0400);
    const std::string sock = dir_ + "/munge.sock";
    pids_.push_back(start({bins_["munged"], "--foreground", "--force", "--key-file=" + dir_ + "/munge.key",
                           "--socket=" + sock, "--pid-file=" + dir_ + "/munged.pid",
                           "--log-file=" + dir_ + "/log/munged.log", "--seed-file=" + dir_ + "/munged.seed"},
                          {}, dir_ + "/log/munged.out", dir_));
    ASSERT_TRUE(wait_until([&] { return fs::exists(sock); }, 20)) << log("munged.out");

    conf_ = dir_ + "/slurm.conf";
    std::ofstream c(conf_);
    c << "ClusterName=deixistest\n"
      << "SlurmctldHost=localhost(127.0.0.1)\n"
      << "SlurmUser=root\nSlurmdUser=root\n"
      << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
      << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << sock << "\n"
      << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\n"
      << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\nSlurmdPidFile=" << dir_ << "/slurmd.pid\n"
      << "SlurmctldLogFile=" << dir_ << "/log/slurmctld.log\nSlurmdLogFile=" << dir_ << "/log/slurmd.log\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nSchedulerType=sched/builtin\n"
      << "SlurmdParameters=config_overrides\nReturnToService=2\nMpiDefault=none\n"
      << "JobCompType=jobcomp/none\nAccountingStorageType=accounting_storage/none\n"
      << "JobAcctGatherType=jobacct_gather/none\nMinJobAge=600\nKillWait=30\n"
      << "NodeName=localhost CPUs=2 NodeAddr=127.0.0.1 State=UNKNOWN\n"
      << "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    c.close();
    env_ = {{"SLURM_CONF", conf_}, {"DEIXIS_BIN", test::deixis_binary()}};
    pids_.push_back(start({bins_["slurmctld"], "-D", "-f", conf_}, env_, dir_ + "/log/slurmctld.out", dir_));
    pids_.push_back(start({bins_["slurmd"], "-D", "-N", "localhost", "-f", conf_}, env_, dir_ + "/log/slurmd.out", dir_));
    ASSERT_TRUE(wait_until([&] { return run({bins_["sinfo"], "-h", "-o", "%T"}).text.find("idle") == 0; }, 60))
        << "the cluster did not come up\n"
        << log("slurmctld.out") << log("slurmd.out") << log("slurmctld.log") << log("slurmd.log");
  }

  void TearDown() override {
    // Stop what we started, by pid, newest first: slurmd, slurmctld, munged.
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) kill(*it, SIGTERM);
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      const pid_t pid = *it;
      int status;
      const bool gone = wait_until([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 20);
      if (!gone) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
      }
    }
  }

  static bool wait_until(const std::function<bool()>& ok, double seconds) {
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds) {
      if (ok()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return ok();
  }
  std::string log(const std::string& name) const {
    return "--- " + name + ":\n" + test::read_file(dir_ + "/log/" + name) + "\n";
  }
  Out run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& extra = {},
          const std::string& cwd = "") {
    auto env = env_;
    for (const auto& [k, v] : extra) env[k] = v;
    const std::string out = dir_ + "/cmd.out";
    fs::remove(out);
    const pid_t pid = start(argv, env, out, cwd);
    int status = 0;
    waitpid(pid, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(out)};
  }
  std::pair<std::string, std::string> submit(const std::string& results, const std::vector<std::string>& args,
                                             const std::map<std::string, std::string>& extra = {}) {
    auto env = extra;
    env["DEIXIS_RESULTS"] = results;
    std::vector<std::string> argv{test::source_path("scripts/slurm/submit"), "experiments/smoke.yaml"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = run(argv, env, test::source_dir());
    EXPECT_EQ(r.exit_code, 0) << r.text;
    std::smatch m;
    if (!std::regex_search(r.text, m, std::regex("array job (\\d+) .*merge job (\\d+)"))) {
      ADD_FAILURE() << "submit printed: " << r.text;
      return {};
    }
    return {m[1], m[2]};
  }
  bool wait_jobs(const std::string& ids, double seconds) {
    return wait_until([&] {
      const auto q = run({bins_["squeue"], "-h", "-j", ids, "-o", "%i %T"});
      return q.exit_code == 0 && q.text.find_first_not_of(" \n") == std::string::npos;
    }, seconds);
  }
  std::string job_state(const std::string& id) {
    const auto r = run({bins_["scontrol"], "show", "job", id});
    std::smatch m;
    return std::regex_search(r.text, m, std::regex("JobState=(\\w+)")) ? std::string(m[1]) : r.text;
  }
  std::string episodes_csv(const std::string& db) {
    const std::string out = dir_ + "/report-" + fs::path(db).stem().string();
    const auto r = run({test::deixis_binary(), "report", db, "--out", out});
    EXPECT_EQ(r.exit_code, 0) << r.text;
    return test::read_file(out + "/episodes.csv");
  }
  std::string slurm_logs(const std::string& results) const {
    std::string s;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(results + "/slurm", ec))
      s += "--- " + e.path().string() + ":\n" + test::read_file(e.path().string());
    return s;
  }

  std::map<std::string, std::string> bins_, env_;
  std::vector<pid_t> pids_;
  std::string dir_, conf_;
};

TEST_F(SlurmCluster, ArrayAndMergeEqualOneProcessAlsoAfterScancelAndResubmit) {
  // The reference: one process, all tasks.
  const std::string single = dir_ + "/single.db";
  const auto one = run({test::deixis_binary(), "run", "experiments/smoke.yaml", "--db", single, "--progress", "none"},
                       {}, test::source_dir());
  ASSERT_EQ(one.exit_code, 0) << one.text;
  const std::string want = episodes_csv(single);
  ASSERT_GT(want.size(), 100u);

  // 1. A 4-task array and its dependent merge.
  const std::string r1 = dir_ + "/results1";
  const auto [array1, merge1] = submit(r1, {"--shards", "4", "--cpus", "1"});
  ASSERT_FALSE(array1.empty());
  ASSERT_TRUE(wait_jobs(array1 + "," + merge1, 300)) << slurm_logs(r1) << log("slurmctld.log");
  EXPECT_EQ(job_state(merge1), "COMPLETED") << slurm_logs(r1);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(fs::exists(r1 + "/smoke.shard-" + std::to_string(k) + ".db")) << k;
  ASSERT_TRUE(fs::exists(r1 + "/smoke.db")) << slurm_logs(r1);
  EXPECT_EQ(episodes_csv(r1 + "/smoke.db"), want);

  // 2. Cancel the array task with the most work mid-run; the merge must not run.
  load::ExperimentOptions lo;
  lo.catalog_dir = test::source_path("catalog");
  lo.environments_dir = test::source_path("environments");
  const auto spec = load::load_experiment(test::source_path("experiments/smoke.yaml"), lo);
  const auto tasks = experiment::expand(spec, experiment::sweep_points(spec));
  int victim = 0, most = -1;
  for (int k = 0; k < 4; ++k) {
    int n = 0;
    for (const auto& t : tasks) n += experiment::in_shard(t, k, 4);
    if (n > most) most = n, victim = k;
  }
  ASSERT_GE(most, 2) << "the smoke experiment is too small to cancel a shard mid-run";
  const std::string r2 = dir_ + "/results2";
  const auto [array2, merge2] = submit(r2, {"--shards", "4", "--cpus", "1"}, {{"DEIXIS_TEST_TASK_DELAY_MS", "2500"}});
  ASSERT_FALSE(array2.empty());
  const std::string victim_job = array2 + "_" + std::to_string(victim);
  const std::string victim_db = r2 + "/smoke.shard-" + std::to_string(victim) + ".db";
  auto stored = [&] {
    try {
      return fs::exists(victim_db) ? store::ResultStore::open_read_only(victim_db).summary().tasks : 0;
    } catch (const std::exception&) {
      return std::int64_t{0};
    }
  };
  ASSERT_TRUE(wait_until([&] { return stored() >= 1; }, 240)) << slurm_logs(r2);
  ASSERT_EQ(run({bins_["scancel"], victim_job}).exit_code, 0);
  ASSERT_TRUE(wait_jobs(array2 + "," + merge2, 300)) << slurm_logs(r2);
  EXPECT_EQ(job_state(victim_job), "CANCELLED") << slurm_logs(r2);
  EXPECT_NE(job_state(merge2), "COMPLETED");
  EXPECT_FALSE(fs::exists(r2 + "/smoke.db")) << "the merge ran without all shards";
  if (most >= 3) {
    EXPECT_LT(stored(), most) << "the cancelled shard finished anyway";
  }
  EXPECT_GE(stored(), 1);  // what it saved before stopping is kept

  // 3. Resubmit only that shard (it resumes from its database) and merge again.
  const auto [array3, merge3] = submit(r2, {"--shards", "4", "--cpus", "1", "--only", std::to_string(victim)});
  ASSERT_FALSE(array3.empty());
  ASSERT_TRUE(wait_jobs(array3 + "," + merge3, 300)) << slurm_logs(r2);
  EXPECT_EQ(job_state(merge3), "COMPLETED") << slurm_logs(r2);
  ASSERT_TRUE(fs::exists(r2 + "/smoke.db")) << slurm_logs(r2);
  EXPECT_EQ(episodes_csv(r2 + "/smoke.db"), want);
}

}  // namespace
}  // namespace deixis
