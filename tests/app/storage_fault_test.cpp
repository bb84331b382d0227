// Issue 8, item 4: storage faults, through the real binary. A database path
// in a missing folder or that is a folder, a read-only or full disk, a
// corrupt or foreign database: a clear error naming the file, exit non-zero,
// no partial report, no existing file changed; what a run committed before
// the disk filled is kept and the next run resumes to the uninterrupted
// result.
//
// Disks are made full or read-only two ways, each test skipping (saying why)
// only when its way is not available:
//   tmpfs     - a small tmpfs mounted for the test (root, mounts allowed);
//               remounted read-only, or filled with a filler file.
//   immutable - chattr +i on an ordinary folder (read-only for root too);
//   fsize     - RLIMIT_FSIZE on the deixis process with SIGXFSZ ignored, so
//               a write past the limit fails with EFBIG (any machine).
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "deixis/store/result_store.hpp"
#include "store/sample_records.hpp"
#include "support/test_paths.hpp"

namespace deixis::test {
namespace {

namespace fs = std::filesystem;

const std::string kSmoke = source_path("experiments/smoke.yaml");
constexpr int kSmokeTasks = 8;

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "  " + x + "\n";
  return s;
}
// Every file under `dir` with its bytes.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    out[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? read_file(e.path().string()) : "<dir>";
  return out;
}

long long stored_tasks(const std::string& db) {
  try {
    if (!fs::exists(db)) return 0;
    return store::ResultStore::open_read_only(db).summary().tasks;
  } catch (const std::exception&) {
    return 0;
  }
}

// ---------------------------------------------------------------- fault makers

class Tmpfs {
 public:
  explicit Tmpfs(const std::string& size) : dir_(temp_dir("tmpfs")) {
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
    if (!mounted_) why_ = std::string("mount -t tmpfs failed: ") + std::strerror(errno);
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }
  const std::string& dir() const { return dir_; }
  bool remount(const std::string& options, unsigned long flags = 0) {
    return ::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | flags, options.empty() ? nullptr : options.c_str()) == 0;
  }

 private:
  std::string dir_, why_;
  bool mounted_ = false;
};

int chattr(const std::string& flag, const std::string& path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1), dup2(null, 2);
    execlp("chattr", "chattr", "-R", flag.c_str(), path.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A folder whose contents cannot change, even for root.
class ReadOnlyFolder {
 public:
  // Puts `files` (name -> bytes) into the folder, then makes it read-only.
  ReadOnlyFolder(const std::string& how, const std::map<std::string, std::string>& files) : how_(how) {
    if (how == "tmpfs") {
      fs_ = std::make_unique<Tmpfs>("8m");
      if (!fs_->mounted()) {
        why_ = fs_->why();
        return;
      }
      dir_ = fs_->dir();
    } else {
      dir_ = temp_dir("immutable");
    }
    for (const auto& [name, bytes] : files) {
      fs::create_directories((fs::path(dir_) / name).parent_path());
      std::ofstream(dir_ + "/" + name, std::ios::binary) << bytes;
    }
    if (how == "tmpfs") {
      ok_ = fs_->remount("", MS_RDONLY);
      if (!ok_) why_ = std::string("remounting the tmpfs read-only failed: ") + std::strerror(errno);
    } else {
      ok_ = chattr("+i", dir_) == 0;
      if (!ok_) why_ = "chattr +i failed (no chattr, or the file system of the temp folder has no immutable flag)";
    }
    if (ok_) {  // root ignores permissions, not these: check that it really is read-only
      const std::string probe = dir_ + "/.probe";
      const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT, 0644);
      if (fd >= 0) {
        ::close(fd);
        ::unlink(probe.c_str());
        ok_ = false;
        why_ = "the folder is still writable";
      }
    }
  }
  ~ReadOnlyFolder() {
    if (how_ == "immutable" && !dir_.empty()) chattr("-i", dir_);  // so the temp folder can be removed
  }
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string how_, dir_, why_;
  std::unique_ptr<Tmpfs> fs_;
  bool ok_ = false;
};

// ---------------------------------------------------------------- the baseline

class StorageFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_dir("storage-base"));
    db_ = new std::string(*dir_ + "/base.db");
    const auto r = run_deixis({"run", kSmoke, "--db", *db_, "--threads", "2", "--progress", "none"}, source_dir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rep = run_deixis({"report", *db_, "--out", *dir_ + "/report"});
    ASSERT_EQ(rep.exit_code, 0) << rep.err;
    episodes_ = new std::string(read_file(*dir_ + "/report/episodes.csv"));
    db_bytes_ = new std::string(read_file(*db_));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete db_;
    delete episodes_;
    delete db_bytes_;
  }
  void SetUp() override {
    if (!episodes_ || episodes_->empty()) GTEST_SKIP() << "the baseline run failed";
    work_ = temp_dir("storage");
  }
  static std::string episodes_of(const std::string& db, const std::string& out) {
    const auto r = run_deixis({"report", db, "--out", out});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_file(out + "/episodes.csv");
  }
  // Run smoke into `db` from the source folder.
  static RunResult run_smoke(const std::string& db, ChildOptions opt = {}) {
    opt.cwd = source_dir();
    return run_deixis_with({"run", kSmoke, "--db", db, "--threads", "1", "--progress", "none"}, opt);
  }

  static std::string* dir_;
  static std::string* db_;
  static std::string* episodes_;
  static std::string* db_bytes_;
  std::string work_;
};
std::string* StorageFaults::dir_ = nullptr;
std::string* StorageFaults::db_ = nullptr;
std::string* StorageFaults::episodes_ = nullptr;
std::string* StorageFaults::db_bytes_ = nullptr;

// ---------------------------------------------------------------- paths

TEST_F(StorageFaults, DatabaseInAMissingFolderIsRefusedAndNoFolderIsMade) {
  const std::string db = work_ + "/no/such/folder/r.db";
  auto r = run_smoke(db);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(db + ": folder " + work_ + "/no/such/folder does not exist"), std::string::npos) << r.err;
  r = run_deixis({"merge", db, *db_});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  r = run_deixis({"report", db, "--out", work_ + "/report"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_TRUE(folder_listing(work_).empty()) << joined(folder_listing(work_));
}

TEST_F(StorageFaults, DatabasePathThatIsAFolderIsRefusedAndTheFolderIsLeftAlone) {
  const std::string folder = work_ + "/results.db";
  fs::create_directory(folder);
  write_temp_file(folder, "keep.txt", "mine\n");
  const auto before = snapshot(work_);
  auto r = run_smoke(folder);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(folder + ": is a folder, not a database file"), std::string::npos) << r.err;
  r = run_deixis({"report", folder, "--out", work_ + "/report"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  r = run_deixis({"merge", folder, *db_});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  r = run_deixis({"compare", folder, *db_});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(snapshot(work_), before);
}

TEST_F(StorageFaults, ReportOutputOverAFileOrWithAFolderInTheWayWritesNothing) {
  const std::string file = write_temp_file(work_, "out", "not a folder\n");
  auto r = run_deixis({"report", *db_, "--out", file});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
  fs::create_directories(work_ + "/rep/index.html");  // a folder where a report file goes
  write_temp_file(work_ + "/rep", "episodes.csv", "old\n");
  const auto before = snapshot(work_);
  r = run_deixis({"report", *db_, "--out", work_ + "/rep"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("index.html: is a folder; nothing written"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(work_), before);
}

// ---------------------------------------------------------------- foreign and corrupt files

struct BadFile {
  std::string name, bytes, words;
};

std::vector<BadFile> bad_files(const std::string& db_path, const std::string& db_bytes, const std::string& dir) {
  std::vector<BadFile> out;
  out.push_back({"notes.db", "these are my notes, not a database\n", "not an SQLite file"});
  out.push_back({"empty.db", "", "empty file"});
  {
    const std::string other = dir + "/.other.db";
    sqlite3* db = nullptr;
    sqlite3_open(other.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE tasks (x); INSERT INTO tasks VALUES (1);", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    out.push_back({"other_app.db", read_file(other), "not a deixis results database"});
    fs::remove(other);
  }
  out.push_back({"truncated.db", db_bytes.substr(0, db_bytes.size() / 2), "truncated"});
  std::string damaged = db_bytes;
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = damaged.size() / 3; i < damaged.size() * 2 / 3; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    damaged[i] = static_cast<char>(x);
  }
  out.push_back({"damaged.db", damaged, "corrupt"});
  // Only the page of a table a report never reads: refused all the same (commands verify before reading).
  int page = 0, page_size = 0;
  {
    sqlite3* db = nullptr;
    sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "SELECT rootpage FROM sqlite_schema WHERE name = 'deixis_meta'", -1, &st, nullptr);
    if (sqlite3_step(st) == SQLITE_ROW) page = sqlite3_column_int(st, 0);
    sqlite3_finalize(st);
    sqlite3_prepare_v2(db, "PRAGMA page_size", -1, &st, nullptr);
    if (sqlite3_step(st) == SQLITE_ROW) page_size = sqlite3_column_int(st, 0);
    sqlite3_finalize(st);
    sqlite3_close(db);
  }
  if (page > 1 && page_size > 0) {
    std::string one_page = db_bytes;
    for (int i = 0; i < page_size; ++i) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      one_page[static_cast<std::size_t>(page - 1) * page_size + i] = static_cast<char>(x);
    }
    out.push_back({"damaged_unread_page.db", one_page, "corrupt"});
  }
  return out;
}

TEST_F(StorageFaults, ForeignAndCorruptDatabasesAreRefusedByEveryCommandAndLeftAsTheyWere) {
  ASSERT_GT(db_bytes_->size(), 8192u);
  const auto bad = bad_files(*db_, *db_bytes_, work_);
  ASSERT_EQ(bad.size(), 6u);
  for (const auto& b : bad) {
    SCOPED_TRACE(b.name);
    const std::string dir = work_ + "/" + fs::path(b.name).stem().string();
    fs::create_directory(dir);
    const std::string path = write_temp_file(dir, b.name, b.bytes);
    auto r = run_smoke(path);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(path + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.words), std::string::npos) << r.err;
    r = run_deixis({"report", path, "--out", dir + "/report"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(b.words), std::string::npos) << r.err;
    r = run_deixis({"merge", dir + "/merged.db", *db_, path});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    r = run_deixis({"merge", path, *db_});  // as the output
    EXPECT_EQ(r.exit_code, 1) << r.err;
    r = run_deixis({"compare", *db_, path});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    // Nothing changed, nothing added (no report folder, no merged database, no SQLite side files).
    EXPECT_EQ(read_file(path), b.bytes);
    EXPECT_EQ(folder_listing(dir), std::vector<std::string>{b.name}) << joined(folder_listing(dir));
  }
}

TEST_F(StorageFaults, ADatabaseOfAnotherExperimentIsRefusedAndUnchanged) {
  const std::string db = work_ + "/other.db";
  fs::copy_file(*db_, db);
  const auto r = run_deixis_with({"run", kSmoke, "--db", db, "--param", "robot.max_speed=2", "--progress", "none"},
                                 in_dir(source_dir()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("different experiment definition"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(db), *db_bytes_);
}

// ---------------------------------------------------------------- read-only

class ReadOnlyDisk : public StorageFaults, public ::testing::WithParamInterface<std::string> {};

TEST_P(ReadOnlyDisk, RunIsRefusedReadingWorksReportsAreNotWritten) {
  const std::string old_html = "<html>an older report</html>\n";
  ReadOnlyFolder ro(GetParam(), {{"smoke.db", *db_bytes_}, {"report/index.html", old_html}});
  if (!ro.ok()) GTEST_SKIP() << GetParam() << ": " << ro.why();
  const auto before = snapshot(ro.dir());

  // Resuming the existing database: refused, untouched.
  auto r = run_smoke(ro.dir() + "/smoke.db");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(ro.dir() + "/smoke.db: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  // A new database there: refused.
  r = run_smoke(ro.dir() + "/new.db");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
  // Merging into it: refused.
  r = run_deixis({"merge", ro.dir() + "/merged.db", *db_});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // A report into it: refused, the old one kept.
  r = run_deixis({"report", *db_, "--out", ro.dir() + "/report"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  r = run_deixis({"report", *db_, "--out", ro.dir() + "/new-report"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(snapshot(ro.dir()), before);

  // Reading a database on a read-only disk works: report and compare.
  EXPECT_EQ(episodes_of(ro.dir() + "/smoke.db", work_ + "/report"), *episodes_);
  r = run_deixis({"compare", *db_, ro.dir() + "/smoke.db"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(snapshot(ro.dir()), before);
}

INSTANTIATE_TEST_SUITE_P(Ways, ReadOnlyDisk, ::testing::Values("tmpfs", "immutable"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// ---------------------------------------------------------------- full disk

// Fills the file system of `dir` with one file until a write fails.
void fill(const std::string& dir) {
  std::ofstream o(dir + "/filler", std::ios::binary);
  const std::string block(64 * 1024, 'x');
  for (int i = 0; i < 1 << 16 && o; ++i) o.write(block.data(), block.size()), o.flush();
  const std::string small(512, 'x');
  for (int i = 0; i < 1 << 10 && o; ++i) o.write(small.data(), small.size()), o.flush();
}

class FullDisk : public StorageFaults, public ::testing::WithParamInterface<std::string> {
 protected:
  // Where the database goes: a tmpfs, or an ordinary folder (fsize).
  bool prepare() {
    if (GetParam() == "tmpfs") {
      fs_ = std::make_unique<Tmpfs>("16m");
      if (!fs_->mounted()) {
        why_ = fs_->why();
        return false;
      }
      dir_here_ = fs_->dir();
    } else {
      dir_here_ = temp_dir("fsize");
    }
    return true;
  }
  // Makes every further growth of a file fail: fill the tmpfs, or cap the
  // child's file size at what its write-ahead log holds now.
  void inject(pid_t child) {
    if (GetParam() == "tmpfs") {
      fill(dir_here_);
    } else {
      std::error_code ec;
      auto size = fs::file_size(dir_here_ + "/smoke.db-wal", ec);
      if (ec || size == 0) size = 4096;
      const rlimit lim{size, size};
      ASSERT_EQ(::prlimit(child, RLIMIT_FSIZE, &lim, nullptr), 0) << std::strerror(errno);
    }
  }
  void release() {
    if (GetParam() == "tmpfs") fs::remove(dir_here_ + "/filler");
  }
  // The words of each way's error.
  std::string words() const { return GetParam() == "tmpfs" ? "full" : "file size limit"; }

  std::unique_ptr<Tmpfs> fs_;
  std::string dir_here_, why_;
};

TEST_P(FullDisk, ARunStopsWithAClearErrorKeepsWhatItStoredAndResumes) {
  if (!prepare()) GTEST_SKIP() << GetParam() << ": " << why_;
  const std::string db = dir_here_ + "/smoke.db";
  // Slow tasks, one thread: the disk fills while most of the run is still to come.
  ChildOptions opt;
  opt.cwd = source_dir();
  opt.env["DEIXIS_TEST_TASK_DELAY_MS"] = "1500";
  if (GetParam() == "fsize") opt.max_file_bytes = 1ull << 40;  // no limit yet, but SIGXFSZ ignored
  const auto c = spawn_deixis({"run", kSmoke, "--db", db, "--threads", "1", "--progress", "none", "--summary-json",
                               dir_here_ + "/summary.json"},
                              opt);
  bool started = false;
  for (int i = 0; i < 30000 && !started; ++i) {  // up to 5 minutes: a slow machine only widens the window
    started = stored_tasks(db) >= 1;
    int status;
    if (!started && waitpid(c.pid, &status, WNOHANG) == c.pid) break;
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(started) << read_file(c.err_path);
  inject(c.pid);
  const auto r = wait_deixis(c);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(db + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(words()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_here_ + "/summary.json"));
  release();

  // What was committed is intact; the rest is missing, not half there.
  {
    const auto s = store::ResultStore::open_read_only(db, /*verify=*/true);
    EXPECT_GE(s.summary().tasks, 1);
    EXPECT_LT(s.summary().tasks, kSmokeTasks);
    EXPECT_EQ(s.summary().episodes, 2 * s.summary().tasks);
  }
  // With space again the same command finishes, and the result is the uninterrupted one.
  const auto again = run_smoke(db);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(episodes_of(db, work_ + "/report"), *episodes_);
}

TEST_P(FullDisk, ADatabaseThatCannotBeCreatedLeavesNothing) {
  if (!prepare()) GTEST_SKIP() << GetParam() << ": " << why_;
  ChildOptions opt;
  if (GetParam() == "tmpfs") fill(dir_here_);
  else opt.max_file_bytes = 4096;  // smaller than an empty database
  const auto before = folder_listing(dir_here_);
  const auto r = run_smoke(dir_here_ + "/smoke.db", opt);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(dir_here_ + "/smoke.db"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(words()), std::string::npos) << r.err;
  EXPECT_EQ(folder_listing(dir_here_), before) << joined(folder_listing(dir_here_));
}

TEST_P(FullDisk, AReportThatDoesNotFitLeavesTheOldOneAsItWas) {
  if (!prepare()) GTEST_SKIP() << GetParam() << ": " << why_;
  // A report of another result set is there already.
  const std::string other = work_ + "/other.db";
  {
    auto s = store::ResultStore::open(other, sample_meta());
    s.write_tasks({sample_task()});
  }
  const std::string out = dir_here_ + "/report";
  ASSERT_EQ(run_deixis({"report", other, "--out", out}).exit_code, 0);
  ChildOptions opt;
  if (GetParam() == "tmpfs") fill(dir_here_);
  else opt.max_file_bytes = 64 * 1024;  // the smoke report's index.html is far larger
  const auto before = snapshot(dir_here_);
  auto r = run_deixis_with({"report", *db_, "--out", out}, opt);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(out + "/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(words()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // A new report folder on the full disk: not left behind either.
  r = run_deixis_with({"report", *db_, "--out", dir_here_ + "/new/report"}, opt);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(snapshot(dir_here_), before) << joined(folder_listing(dir_here_));
  release();
  // With space again it is written.
  EXPECT_EQ(episodes_of(*db_, out), *episodes_);
}

INSTANTIATE_TEST_SUITE_P(Ways, FullDisk, ::testing::Values("tmpfs", "fsize"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace deixis::test
