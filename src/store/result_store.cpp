#include "deixis/store/result_store.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deixis/common/error.hpp"
#include "deixis/common/files.hpp"
#include "deixis/common/hash.hpp"
#include "deixis/common/utc.hpp"
#include "deixis/common/version.hpp"
#include "store_impl.hpp"

namespace deixis::store {

namespace fs = std::filesystem;
using detail::Stmt;
using detail::link_into_place;
using detail::remove_db_files;
using detail::temp_beside;

std::string_view to_string(TaskStatus s) {
  switch (s) {
    case TaskStatus::done: return "done";
    case TaskStatus::error: return "error";
    case TaskStatus::crashed: return "crashed";
  }
  return "error";
}

std::optional<TaskStatus> parse_task_status(std::string_view s) {
  if (s == "done") return TaskStatus::done;
  if (s == "error") return TaskStatus::error;
  if (s == "crashed") return TaskStatus::crashed;
  return std::nullopt;
}

namespace detail {

std::string describe(int rc) {
  switch (rc & 0xff) {
    case SQLITE_FULL: return "the disk (or the file system's quota) is full";
    case SQLITE_READONLY: return "the database is read-only (file permissions or a read-only file system)";
    case SQLITE_CANTOPEN: return "cannot open the file (missing folder, a folder of that name, or no permission)";
    case SQLITE_NOTADB: return "not an SQLite database";
    case SQLITE_CORRUPT: return "the database file is corrupt";
    case SQLITE_IOERR: return "input/output error (failing disk, network file system, or file removed)";
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return fmt::format("locked by another process (waited {} s)", kBusyTimeoutMs / 1000);
    case SQLITE_PERM: return "permission denied";
    case SQLITE_NOMEM: return "out of memory";
    case SQLITE_CONSTRAINT: return "a row broke a database constraint (duplicate key or invalid value)";
    case SQLITE_TOOBIG: return "a value is too large to store";
    case SQLITE_PROTOCOL: return "file locking failed (network file system?)";
    default: return sqlite3_errstr(rc);
  }
}

// Why writing `path` failed when the system can tell: the process's file
// size limit or a full file system (SQLite reports both as plain I/O errors
// at times, and errno is gone by the time it returns). "" when neither.
std::string diagnose_write_failure(const std::string& path) {
  rlimit lim{};
  if (::getrlimit(RLIMIT_FSIZE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
    // The database, its side files, and the temporary it is built in.
    for (const auto& f : {path, path + "-wal", path + "-journal", temp_beside(path, "creating"),
                          temp_beside(path, "merging"), temp_beside(path, "merging") + "-wal"}) {
      std::error_code ec;
      const auto size = fs::file_size(f, ec);
      if (!ec && size + 65536 > lim.rlim_cur)
        return fmt::format("the file size limit is reached (ulimit -f: {} bytes)", lim.rlim_cur);
    }
  }
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  struct statvfs v {};
  if (::statvfs(dir.c_str(), &v) == 0 && static_cast<std::uint64_t>(v.f_bavail) * v.f_frsize < 65536)
    return describe(SQLITE_FULL);
  return "";
}

void fail(sqlite3* db, int rc, const std::string& path, std::string_view doing) {
  std::string detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  const int primary = rc & 0xff;
  std::string words = describe(rc);
  if (primary == SQLITE_IOERR || primary == SQLITE_FULL) {
    if (auto why = diagnose_write_failure(path); !why.empty()) words = why;
  } else if (primary == SQLITE_CANTOPEN && db && sqlite3_system_errno(db) != 0) {
    detail += fmt::format("; {}", std::strerror(sqlite3_system_errno(db)));
  }
  const std::string msg = fmt::format("{}: {}: {} (sqlite: {})", path, doing, words, detail);
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT) throw NotADeixisDatabase(msg);
  throw StoreError(msg);
}

Stmt::Stmt(sqlite3* db, const std::string& path, std::string_view sql) : db_(db), path_(path), sql_(sql) {
  const int rc = sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &s_, nullptr);
  if (rc != SQLITE_OK) fail(db, rc, path, "reading the database");
}
Stmt::~Stmt() { sqlite3_finalize(s_); }

static void check_bind(sqlite3* db, int rc, const std::string& path) {
  if (rc != SQLITE_OK) fail(db, rc, path, "binding a value");
}
Stmt& Stmt::bind(int i, std::string_view v) {
  check_bind(db_, sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT), path_);
  return *this;
}
Stmt& Stmt::bind(int i, double v) {
  check_bind(db_, std::isnan(v) ? sqlite3_bind_null(s_, i) : sqlite3_bind_double(s_, i, v), path_);
  return *this;
}
Stmt& Stmt::bind(int i, std::int64_t v) {
  check_bind(db_, sqlite3_bind_int64(s_, i, v), path_);
  return *this;
}
Stmt& Stmt::bind_u64(int i, std::uint64_t v) { return bind(i, static_cast<std::int64_t>(v)); }
Stmt& Stmt::bind_blob(int i, const std::string& bytes) {
  check_bind(db_, sqlite3_bind_blob(s_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT), path_);
  return *this;
}

bool Stmt::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, rc, path_, sqlite3_stmt_readonly(s_) ? "reading the database" : "writing the database");
}
void Stmt::run() {
  while (step()) {
  }
}
void Stmt::reset() {
  sqlite3_reset(s_);
  sqlite3_clear_bindings(s_);
}

std::string Stmt::text(int c) const {
  const auto* p = sqlite3_column_text(s_, c);
  return p ? std::string(reinterpret_cast<const char*>(p), sqlite3_column_bytes(s_, c)) : std::string();
}
double Stmt::real(int c) const {
  const int type = sqlite3_column_type(s_, c);
  if (type == SQLITE_NULL) return std::numeric_limits<double>::quiet_NaN();
  if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) bad_value(c, "is not a number");
  return sqlite3_column_double(s_, c);
}
std::int64_t Stmt::integer(int c) const {
  if (sqlite3_column_type(s_, c) != SQLITE_INTEGER) bad_value(c, "is not a whole number");
  return sqlite3_column_int64(s_, c);
}
std::string Stmt::where(int c) const {
  const char* table = sqlite3_column_table_name(s_, c);
  const char* origin = sqlite3_column_origin_name(s_, c);
  const char* name = origin ? origin : sqlite3_column_name(s_, c);
  return table ? fmt::format("table '{}', column '{}'", table, name ? name : "?")
               : fmt::format("column '{}'", name ? name : "?");
}
void Stmt::bad_value(int c, std::string_view why) const {
  std::string shown;
  switch (sqlite3_column_type(s_, c)) {
    case SQLITE_NULL: shown = "NULL"; break;
    case SQLITE_BLOB: shown = fmt::format("a {}-byte blob", sqlite3_column_bytes(s_, c)); break;
    default: {
      std::string v = text(c);
      if (v.size() > 40) v = v.substr(0, 40) + "...";
      shown = "'" + v + "'";
    }
  }
  throw NotADeixisDatabase(fmt::format("{}: {}: {} {} (a tampered or corrupt database; refusing to read it)", path_,
                                       where(c), shown, why));
}
std::string Stmt::blob(int c) const {
  const void* p = sqlite3_column_blob(s_, c);
  return p ? std::string(static_cast<const char*>(p), sqlite3_column_bytes(s_, c)) : std::string();
}
bool Stmt::is_null(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }

// Trace blob, f64le-v2: per sample t, x, y, heading, head_pan, cam_left,
// cam_right, speed as little-endian float64, then command_index as
// little-endian int32 (68 bytes): full precision (a 12 m path near x = 1e9 m
// is still a path). f32le-v1 (float32, 36 bytes) is read from older files.
constexpr std::size_t kTraceSampleBytes = 8 * 8 + 4;
constexpr std::size_t kTraceSampleBytesV1 = 9 * 4;

std::string encode_trace(const std::vector<TracePoint>& samples) {
  std::string out;
  out.reserve(samples.size() * kTraceSampleBytes);
  auto put = [&out](std::uint64_t b, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((b >> (8 * i)) & 0xff));
  };
  for (const auto& p : samples) {
    for (double v : {p.t, p.x, p.y, p.heading_deg, p.head_pan_deg, p.cam_left_deg, p.cam_right_deg, p.speed})
      put(std::bit_cast<std::uint64_t>(v), 8);
    put(static_cast<std::uint32_t>(p.command_index), 4);
  }
  return out;
}

std::vector<TracePoint> decode_trace(const std::string& blob, const std::string& format, const std::string& path) {
  const bool v1 = format == "f32le-v1";
  if (!v1 && format != kTraceFormat)
    throw NotADeixisDatabase(fmt::format("{}: unknown trace format '{}'", path, format));
  const std::size_t bytes = v1 ? kTraceSampleBytesV1 : kTraceSampleBytes;
  if (blob.size() % bytes != 0)
    throw NotADeixisDatabase(fmt::format("{}: a stored trace has {} bytes, not a multiple of {} (corrupt)", path,
                                         blob.size(), bytes));
  std::vector<TracePoint> out(blob.size() / bytes);
  const auto* b = reinterpret_cast<const unsigned char*>(blob.data());
  auto get = [&b](int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
    b += n;
    return v;
  };
  for (auto& p : out) {
    double* fields[] = {&p.t, &p.x, &p.y, &p.heading_deg, &p.head_pan_deg, &p.cam_left_deg, &p.cam_right_deg, &p.speed};
    for (double* f : fields)
      *f = v1 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(get(4)))) : std::bit_cast<double>(get(8));
    p.command_index = static_cast<std::int32_t>(static_cast<std::uint32_t>(get(4)));
  }
  return out;
}

}  // namespace detail

namespace {

// The tables around tasks and episodes; those two are generated from their
// column lists (columns.cpp) and inserted where the marker lines stand.
constexpr const char* kSchemaHead = R"sql(
CREATE TABLE deixis_meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE experiment (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL, config_json TEXT NOT NULL, config_hash TEXT NOT NULL,
  code_version TEXT NOT NULL, host TEXT NOT NULL, created_utc TEXT NOT NULL, updated_utc TEXT NOT NULL);
CREATE TABLE runs (
  run_id INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, ended_utc TEXT NOT NULL DEFAULT '',
  code_version TEXT NOT NULL, host TEXT NOT NULL, details_json TEXT NOT NULL, status TEXT NOT NULL,
  tasks_written INTEGER NOT NULL DEFAULT 0);
CREATE TABLE environments (
  name TEXT NOT NULL, file_hash TEXT NOT NULL, yaml TEXT NOT NULL,
  PRIMARY KEY (name, file_hash)) WITHOUT ROWID;
)sql";
constexpr const char* kSchemaTail = R"sql(
CREATE INDEX tasks_by_identity ON tasks
  (experiment, environment, start_id, goal_id, primitive_set, sweep_point, env_hash, task_id);
CREATE TABLE traces (
  task_id TEXT NOT NULL REFERENCES tasks (task_id) ON DELETE CASCADE, repetition INTEGER NOT NULL,
  format TEXT NOT NULL, n_samples INTEGER NOT NULL, samples BLOB NOT NULL,
  PRIMARY KEY (task_id, repetition)) WITHOUT ROWID;
CREATE TABLE attempts (
  task_id TEXT PRIMARY KEY, attempts INTEGER NOT NULL, last_started_utc TEXT NOT NULL) WITHOUT ROWID;
CREATE VIEW episodes_full AS
  SELECT t.experiment, t.task_id, t.environment, t.env_hash, t.start_id, t.goal_id, t.primitive_set,
         t.sweep_point, t.status AS task_status, t.plan_status, t.plan_commands, t.plan_n_commands, t.plan_budget,
         t.plan_best_distance_m, t.plan_validation_runs, t.plan_validation_successes, t.plan_success_lb,
         t.plan_accepted, t.plan_search, e.repetition, e.seed,
         e.success, e.outcome, e.detail, e.commands_issued, e.commands_completed, e.path_length_m,
         e.reference_length_m, e.spl, e.sim_time_s, e.min_clearance_m, e.steps, e.final_x, e.final_y,
         e.failed_command, e.failed_primitive, e.failure_x, e.failure_y, e.goal_distance_m
  FROM episodes e JOIN tasks t USING (task_id);
)sql";

std::string schema_sql() {
  return std::string(kSchemaHead) + detail::create_tasks_sql() + detail::create_episodes_sql() + kSchemaTail;
}

constexpr const char* kTables[] = {"deixis_meta", "experiment", "runs",   "environments",
                                   "tasks",       "episodes",   "traces", "attempts"};

constexpr const char* kSelectTraces =
    "SELECT repetition, format, samples FROM traces WHERE task_id = ?1 ORDER BY repetition";
constexpr const char* kSelectTrace = "SELECT format, samples FROM traces WHERE task_id = ?1 AND repetition = ?2";
constexpr const char* kInsertTrace =
    "INSERT INTO traces (task_id, repetition, format, n_samples, samples) VALUES (?1, ?2, ?3, ?4, ?5)";
constexpr const char* kTaskExists = "SELECT 1 FROM tasks WHERE task_id = ?1";
constexpr const char* kSelectAttempts = "SELECT attempts FROM attempts WHERE task_id = ?1";
constexpr const char* kDeleteAttempts = "DELETE FROM attempts WHERE task_id = ?1";
constexpr const char* kUpsertAttempt =
    "INSERT INTO attempts (task_id, attempts, last_started_utc) VALUES (?1, 1, ?2) "
    "ON CONFLICT (task_id) DO UPDATE SET attempts = attempts + 1, last_started_utc = excluded.last_started_utc";
constexpr const char* kTouchExperiment = "UPDATE experiment SET updated_utc = ?1 WHERE id = 1";
constexpr const char* kCountRun = "UPDATE runs SET tasks_written = tasks_written + ?1 WHERE run_id = ?2";

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// Checks the raw file header before SQLite touches the file, so a foreign
// file is refused without being opened for writing.
// Returns the file's schema version.
int sniff(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw StoreError(fmt::format("{}: cannot read the file: {}", path, ec.message()));
  if (size == 0)
    throw NotADeixisDatabase(fmt::format(
        "{}: is an empty file, not a deixis results database; refusing to use it (remove it or choose another path)",
        path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StoreError(fmt::format("{}: cannot read the file: {}", path, std::strerror(errno)));
  unsigned char h[100] = {0};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const auto got = in.gcount();
  if (got < 100 || std::memcmp(h, "SQLite format 3", 16) != 0)
    throw NotADeixisDatabase(
        fmt::format("{}: is not a deixis results database (not an SQLite file); refusing to touch it", path));
  const std::uint32_t app = be32(h + 68);
  if (app != static_cast<std::uint32_t>(detail::kApplicationId))
    throw NotADeixisDatabase(fmt::format(
        "{}: is an SQLite database but not a deixis results database (application_id 0x{:08x}, expected 0x{:08x}); "
        "refusing to touch it",
        path, app, static_cast<std::uint32_t>(detail::kApplicationId)));
  const std::uint32_t schema = be32(h + 60);
  if (schema > static_cast<std::uint32_t>(detail::kSchemaVersion))
    throw NotADeixisDatabase(fmt::format("{}: was written by a newer deixis (schema {}; this build reads up to {})",
                                         path, schema, detail::kSchemaVersion));
  if (schema == 0) throw NotADeixisDatabase(fmt::format("{}: is an incomplete deixis database (no schema)", path));
  // Truncation: the header's page count is trustworthy when its valid-for
  // number matches the change counter and no WAL holds newer pages.
  std::uint64_t page_size = (std::uint32_t(h[16]) << 8) | h[17];
  if (page_size == 1) page_size = 65536;
  const std::uint64_t pages = be32(h + 28);
  const bool header_valid = be32(h + 24) == be32(h + 92);
  const auto wal_size = fs::file_size(path + "-wal", ec);
  const bool wal_has_frames = !ec && wal_size > 0;
  if (header_valid && !wal_has_frames && pages > 0 && size < pages * page_size)
    throw NotADeixisDatabase(fmt::format(
        "{}: is a truncated deixis results database ({} bytes, its header says {}); refusing to use it", path, size,
        pages * page_size));
  return static_cast<int>(schema);
}

// A file of an older schema is read (its missing columns as their defaults)
// but never written: results of two schemas in one file would mix meanings.
void refuse_older_for_writing(const std::string& path, int schema) {
  if (schema < detail::kSchemaVersion)
    throw StoreError(fmt::format(
        "{}: was written by an older deixis (schema {}; this build writes schema {}); refusing to add results to it "
        "(report and compare read it; `deixis merge NEW.db {}` copies it into a new database)",
        path, schema, detail::kSchemaVersion, path));
}

// Path checks shared by every open: a clear word before SQLite's generic one.
void check_existing_file(const std::string& path) {
  if (path.empty()) throw StoreError("empty database path");
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (fs::is_directory(st)) throw StoreError(fmt::format("{}: is a folder, not a database file", path));
  if (!fs::exists(st)) {
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (!fs::is_directory(dir, ec)) throw StoreError(fmt::format("{}: folder {} does not exist", path, dir.string()));
    throw StoreError(fmt::format("{}: no such file", path));
  }
  if (const auto why = not_a_regular_file(path); !why.empty()) throw StoreError(fmt::format("{}: {}", path, why));
}

std::string percent_encode_path(const std::string& p) {
  std::string out;
  for (unsigned char c : p) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~')
      out.push_back(static_cast<char>(c));
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

}  // namespace

void detail::remove_db_files(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
}

namespace {

ExperimentMeta normalized(const ExperimentMeta& in) {
  ExperimentMeta m = in;
  if (m.name.empty()) throw contract_violation("experiment metadata without a name");
  try {
    m.config_json = nlohmann::json::parse(in.config_json.empty() ? std::string("{}") : in.config_json).dump();
  } catch (const nlohmann::json::exception& e) {
    throw contract_violation(fmt::format("experiment '{}': config_json is not valid JSON: {}", m.name, e.what()));
  }
  m.config_hash = hex64(stable_hash(m.config_json));
  if (m.code_version.empty()) m.code_version = code_version();
  if (m.host.empty()) m.host = host_name();
  return m;
}

std::unique_ptr<ResultStore::Impl> connect(const std::string& path, bool read_only) {
  auto im = std::make_unique<ResultStore::Impl>();
  im->path = path;
  im->read_only = read_only;
  int flags = SQLITE_OPEN_READWRITE;
  std::string target = path;
  if (read_only) {
    flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    const fs::path abs = fs::absolute(path);
    // In a folder we cannot write (a read-only share) no writer can exist and
    // SQLite could not create its -shm file: read the file as immutable.
    const bool dir_writable = ::access(abs.parent_path().c_str(), W_OK) == 0;
    target = "file:" + percent_encode_path(abs.string()) + (dir_writable ? "" : "?immutable=1");
  }
  const int rc = sqlite3_open_v2(target.c_str(), &im->db, flags, nullptr);
  if (rc != SQLITE_OK) detail::fail(im->db, rc, path, "opening the database");
  sqlite3_extended_result_codes(im->db, 1);
  sqlite3_busy_timeout(im->db, detail::kBusyTimeoutMs);
  im->exec("PRAGMA foreign_keys = ON", "opening the database");
  if (!read_only) {
    if (sqlite3_db_readonly(im->db, "main") == 1)
      throw StoreError(fmt::format("{}: cannot write results: {}", path, detail::describe(SQLITE_READONLY)));
    im->exec("PRAGMA synchronous = NORMAL", "opening the database");
  }
  return im;
}

void quick_check(ResultStore::Impl& im) {
  Stmt s(im.db, im.path, "PRAGMA quick_check(1)");
  const std::string r = s.step() ? s.text(0) : std::string("no answer");
  if (r != "ok") throw NotADeixisDatabase(fmt::format("{}: the database file is corrupt ({})", im.path, r));
}

void write_meta_row(ResultStore::Impl& im, const ExperimentMeta& m, const char* sql) {
  auto& s = im.st(sql);
  s.bind(1, m.name).bind(2, m.config_json).bind(3, m.config_hash).bind(4, m.code_version).bind(5, m.host);
  s.bind(6, m.created_utc).bind(7, m.updated_utc);
  s.run();
  s.reset();
}

// Builds a complete database at `path` (must not exist). The header's
// application_id is written before WAL is switched on, so it is in the main
// file from the start and a sniff never needs the WAL.
// Messages name `shown`: the file the user asked for, not the temporary.
void create_file(const std::string& path, const ExperimentMeta& m, const std::string& shown) {
  auto im = std::make_unique<ResultStore::Impl>();
  im->path = shown;
  const int rc = sqlite3_open_v2(path.c_str(), &im->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) detail::fail(im->db, rc, shown, "creating the database");
  sqlite3_extended_result_codes(im->db, 1);
  // A private temporary file until linked into place: no journal or syncs
  // while building it; one fsync at the end (sync_file).
  im->exec("PRAGMA journal_mode = MEMORY; PRAGMA synchronous = OFF", "creating the database");
  im->exec("BEGIN IMMEDIATE", "creating the database");
  const std::string pragmas = fmt::format("PRAGMA application_id = {}; PRAGMA user_version = {};",
                                          detail::kApplicationId, detail::kSchemaVersion);
  im->exec(pragmas.c_str(), "creating the database");
  im->exec(schema_sql().c_str(), "creating the database");
  for (const auto& [k, v] : {std::pair<const char*, std::string>{"format", "deixis results"},
                             {"schema_version", std::to_string(detail::kSchemaVersion)},
                             {"trace_format", detail::kTraceFormat},
                             {"created_by", "deixis " + version() + " (" + code_version() + ")"}}) {
    auto& s = im->st("INSERT INTO deixis_meta (key, value) VALUES (?1, ?2)");
    s.bind(1, k).bind(2, v).run();
    s.reset();
  }
  write_meta_row(*im, m,
                 "INSERT INTO experiment (id, name, config_json, config_hash, code_version, host, created_utc, "
                 "updated_utc) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  im->exec("COMMIT", "creating the database");
  im->exec("PRAGMA journal_mode = WAL", "creating the database");
  im.reset();  // closes: checkpoints and removes the WAL
  const int fd = ::open(path.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced) throw StoreError(fmt::format("{}: cannot flush the new database to disk: {}", shown, std::strerror(errno)));
}

// create_file, or on failure nothing left behind at `path`.
void create_file_or_clean(const std::string& path, const ExperimentMeta& m, const std::string& shown) {
  try {
    create_file(path, m, shown);
  } catch (...) {
    remove_db_files(path);
    throw;
  }
}

}  // namespace

// Puts a freshly built temporary file at `path` without ever replacing a file
// that appeared there meanwhile. Returns false when one did (tmp removed).
bool detail::link_into_place(const std::string& tmp, const std::string& path) {
  if (::link(tmp.c_str(), path.c_str()) == 0) {
    ::unlink(tmp.c_str());
    return true;
  }
  const int err = errno;
  if (err == EEXIST) {
    remove_db_files(tmp);
    return false;
  }
  // File systems without hard links: rename, after checking (a small race).
  std::error_code ec;
  if (fs::exists(path, ec)) {
    remove_db_files(tmp);
    return false;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    remove_db_files(tmp);
    throw StoreError(fmt::format("{}: cannot move the new database into place: {}", path, ec.message()));
  }
  return true;
}

std::string detail::temp_beside(const std::string& path, const char* what) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  return (dir / fmt::format(".{}.{}.{}", p.filename().string(), what, ::getpid())).string();
}

namespace {

// SQLite adds -wal and -shm files beside a WAL database it opens (a reader
// leaves them). A file we refuse must not get any: those this open added
// are removed again (a -wal only while empty, so no committed data is lost).
class SideFiles {
 public:
  explicit SideFiles(const std::string& path) : path_(path) {
    std::error_code ec;
    had_wal_ = fs::exists(path + "-wal", ec);
    had_shm_ = fs::exists(path + "-shm", ec);
  }
  void remove_added() const {
    std::error_code ec;
    const std::string wal = path_ + "-wal";
    if (had_wal_) return;  // someone else's: their -shm may be in use
    if (fs::exists(wal, ec)) {
      if (fs::file_size(wal, ec) != 0 || ec) return;
      fs::remove(wal, ec);
    }
    if (!had_shm_) fs::remove(path_ + "-shm", ec);
  }

 private:
  std::string path_;
  bool had_wal_ = false, had_shm_ = false;
};

// Runs `fn` on a fresh connection; if it throws, closes it and removes the side files it added.
template <class Fn>
std::unique_ptr<ResultStore::Impl> connect_checked(const std::string& path, bool read_only, Fn&& fn) {
  const SideFiles side(path);
  std::unique_ptr<ResultStore::Impl> im;
  try {
    im = connect(path, read_only);
    fn(*im);
  } catch (...) {
    im.reset();
    side.remove_added();
    throw;
  }
  return im;
}

void check_creatable(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw StoreError(fmt::format("{}: folder {} does not exist", path, dir.string()));
  if (::access(dir.c_str(), W_OK) != 0)
    throw StoreError(fmt::format("{}: cannot create the database: folder {} is not writable ({})", path, dir.string(),
                                 std::strerror(errno)));
}

}  // namespace

// ---------------------------------------------------------------- Impl

ResultStore::Impl::~Impl() {
  stmts_.clear();
  if (db) sqlite3_close_v2(db);
}

Stmt& ResultStore::Impl::st(const char* sql) {
  auto it = stmts_.find(sql);
  if (it == stmts_.end()) {
    // Prepared before it is cached: a statement that fails to prepare (a
    // tampered schema) leaves no empty slot for exec() to reset.
    auto made = std::make_unique<Stmt>(db, path, sql);
    it = stmts_.emplace(sql, std::move(made)).first;
  }
  it->second->reset();
  return *it->second;
}

void ResultStore::Impl::exec(const char* sql, std::string_view doing) {
  for (auto& [k, s] : stmts_) s->reset();  // COMMIT/ROLLBACK want no statement in progress
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) detail::fail(db, rc, path, doing);
}

void ResultStore::Impl::load_meta() {
  {
    Stmt v(db, path, "PRAGMA user_version");
    schema = v.step() ? static_cast<int>(v.integer(0)) : 0;
  }
  {
    Stmt s(db, path, "SELECT name FROM sqlite_schema WHERE type = 'table'");
    std::vector<std::string> have;
    while (s.step()) have.push_back(s.text(0));
    for (const char* t : kTables)
      if (std::find(have.begin(), have.end(), t) == have.end())
        throw NotADeixisDatabase(fmt::format("{}: is not a complete deixis results database (no table '{}')", path, t));
  }
  // Every column this schema version has, by name: a renamed or dropped one
  // is named here, instead of failing in whichever statement first reads it.
  auto check_columns = [&](const char* table, auto columns) {
    Stmt c(db, path, fmt::format("SELECT name FROM pragma_table_info('{}')", table));
    std::vector<std::string> have;
    while (c.step()) have.push_back(c.text(0));
    for (const auto& col : columns)
      if (col.since <= schema && std::find(have.begin(), have.end(), col.name) == have.end())
        throw NotADeixisDatabase(fmt::format(
            "{}: table '{}' has no column '{}' (renamed or dropped: not a database deixis wrote, schema {})", path,
            table, col.name, schema));
  };
  check_columns("tasks", detail::task_columns());
  check_columns("episodes", detail::episode_columns());
  Stmt s(db, path,
         "SELECT name, config_json, config_hash, code_version, host, created_utc, updated_utc FROM experiment "
         "WHERE id = 1");
  if (!s.step()) throw NotADeixisDatabase(fmt::format("{}: is a deixis database without an experiment record", path));
  meta = {s.text(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6)};
  // The definition must be what its hash says: an edited config would label
  // results with a definition that did not make them.
  std::string canonical;
  try {
    canonical = nlohmann::json::parse(meta.config_json).dump();
  } catch (const nlohmann::json::exception& e) {
    s.bad_value(1, fmt::format("is not valid JSON ({})", e.what()));
  }
  if (hex64(stable_hash(canonical)) != meta.config_hash)
    s.bad_value(1, fmt::format("does not match the config_hash beside it ({}): edited after it was written",
                               meta.config_hash));
}

void ResultStore::Impl::insert_task(const TaskRecord& t, int attempts) {
  if (t.task_id.empty()) throw contract_violation(fmt::format("{}: a task record without a task_id", path));
  auto& s = st(detail::insert_task_sql());
  int i = 0;
  for (const auto& c : detail::task_columns()) c.bind(s, ++i, t, attempts);
  s.run();
  for (const auto& e : t.episodes) {
    auto& q = st(detail::insert_episode_sql());
    int j = 0;
    for (const auto& c : detail::episode_columns()) c.bind(q, ++j, t.task_id, e);
    q.run();
  }
  for (const auto& [rep, samples] : t.traces) {
    auto& q = st(kInsertTrace);
    q.bind(1, t.task_id).bind(2, rep).bind(3, detail::kTraceFormat).bind(4, static_cast<std::int64_t>(samples.size()));
    q.bind_blob(5, detail::encode_trace(samples));
    q.run();
  }
}

TaskRecord ResultStore::Impl::read_task(const Stmt& s) {
  TaskRecord t;
  int i = 0;
  for (const auto& c : detail::task_columns()) {
    try {
      c.read(s, i, t);
    } catch (const std::logic_error& e) {  // invalid_argument, out_of_range: a value out of its range
      s.bad_value(i, fmt::format("is invalid ({})", e.what()));
    }
    ++i;
  }
  return t;
}

void ResultStore::Impl::load_episodes(TaskRecord& t) {
  auto& s = st(detail::select_episodes_sql(schema));
  s.bind(1, t.task_id);
  t.episodes.clear();
  while (s.step()) {
    EpisodeRow e;
    int i = 0;
    for (const auto& c : detail::episode_columns()) {
      try {
        c.read(s, i, e);
      } catch (const std::logic_error& e) {  // invalid_argument, out_of_range
        s.bad_value(i, fmt::format("is invalid (task {}: {})", t.task_id, e.what()));
      }
      ++i;
    }
    t.episodes.push_back(std::move(e));
  }
  s.reset();
}

void ResultStore::Impl::load_traces(TaskRecord& t) {
  auto& s = st(kSelectTraces);
  s.bind(1, t.task_id);
  t.traces.clear();
  while (s.step()) t.traces.emplace_back(static_cast<int>(s.integer(0)), detail::decode_trace(s.blob(2), s.text(1), path));
  s.reset();
}

Transaction::Transaction(ResultStore::Impl& im, bool write) : im_(im) {
  if (im.in_transaction()) return;
  im.exec(write ? "BEGIN IMMEDIATE" : "BEGIN", write ? "starting to write" : "starting to read");
  owns_ = true;
}
Transaction::~Transaction() {
  if (!owns_ || !im_.in_transaction()) return;
  try {
    im_.exec("ROLLBACK", "rolling back");
  } catch (const std::exception&) {  // the connection closes anyway; SQLite rolls back then
  }
}
void Transaction::commit() {
  if (!owns_) return;
  im_.exec("COMMIT", "saving results");
  owns_ = false;
}

ResultStore MergeAccess::create_at(const std::string& path, const ExperimentMeta& meta, const std::string& shown) {
  check_creatable(shown);
  create_file_or_clean(path, meta, shown);
  auto im = connect(path, false);
  im->path = shown;  // messages only: the connection keeps its own file
  im->load_meta();
  return ResultStore(std::move(im));
}

// ---------------------------------------------------------------- ResultStore

ResultStore::ResultStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultStore::ResultStore(ResultStore&&) noexcept = default;
ResultStore& ResultStore::operator=(ResultStore&&) noexcept = default;
ResultStore::~ResultStore() = default;

const std::string& ResultStore::path() const { return impl_->path; }
bool ResultStore::read_only() const { return impl_->read_only; }
const ExperimentMeta& ResultStore::meta() const { return impl_->meta; }

ResultStore ResultStore::open(const std::string& path, const ExperimentMeta& meta_in, bool force) {
  ExperimentMeta meta = normalized(meta_in);
  if (path.empty()) throw StoreError("empty database path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw StoreError(fmt::format("{}: is a folder, not a database file", path));
  if (!fs::exists(fs::symlink_status(path, ec))) {
    check_creatable(path);
    meta.created_utc = meta.updated_utc = utc_now();
    const std::string tmp = temp_beside(path, "creating");
    remove_db_files(tmp);
    create_file_or_clean(tmp, meta, path);
    link_into_place(tmp, path);  // false: another process created it first; open theirs
  }
  check_existing_file(path);
  if (force && sniff(path) < detail::kSchemaVersion) {
    // force over an older schema: its results are discarded, as for another
    // definition, by a new file in its place (its columns differ).
    remove_db_files(path);
    return open(path, meta_in, false);
  }
  refuse_older_for_writing(path, sniff(path));
  auto im = connect_checked(path, false, [](Impl& c) {
    quick_check(c);
    c.load_meta();
  });
  if (im->meta.name != meta.name || im->meta.config_hash != meta.config_hash) {
    if (!force)
      throw ExperimentMismatch(fmt::format(
          "{}: holds results of a different experiment definition (experiment '{}', config {}; this one is '{}', "
          "config {}); refusing to mix them (force replaces its results; or choose another database)",
          path, im->meta.name, im->meta.config_hash, meta.name, meta.config_hash));
    Transaction tx(*im, true);
    for (const char* sql : {"DELETE FROM traces", "DELETE FROM episodes", "DELETE FROM tasks", "DELETE FROM attempts",
                            "DELETE FROM environments", "DELETE FROM runs"})
      im->exec(sql, "replacing old results");
    meta.created_utc = meta.updated_utc = utc_now();
    write_meta_row(*im, meta,
                   "UPDATE experiment SET name = ?1, config_json = ?2, config_hash = ?3, code_version = ?4, "
                   "host = ?5, created_utc = ?6, updated_utc = ?7 WHERE id = 1");
    tx.commit();
    im->load_meta();
  }
  return ResultStore(std::move(im));
}

ResultStore ResultStore::open_read_only(const std::string& path, bool verify) {
  check_existing_file(path);
  sniff(path);
  auto im = connect_checked(path, true, [verify](Impl& c) {
    if (verify) quick_check(c);
    c.load_meta();
  });
  return ResultStore(std::move(im));
}

static void require_writable(const ResultStore::Impl& im) {
  if (im.read_only) throw std::logic_error(fmt::format("{}: opened read-only", im.path));
}

std::int64_t ResultStore::begin_run(const std::string& details_json) {
  require_writable(*impl_);
  std::string details;
  try {
    details = nlohmann::json::parse(details_json.empty() ? std::string("{}") : details_json).dump();
  } catch (const nlohmann::json::exception& e) {
    throw contract_violation(fmt::format("run details are not valid JSON: {}", e.what()));
  }
  auto& s = impl_->st(
      "INSERT INTO runs (started_utc, code_version, host, details_json, status) VALUES (?1, ?2, ?3, ?4, 'running')");
  s.bind(1, utc_now()).bind(2, code_version()).bind(3, host_name()).bind(4, details).run();
  s.reset();
  impl_->run_id = sqlite3_last_insert_rowid(impl_->db);
  return impl_->run_id;
}

void ResultStore::end_run(std::string_view status) {
  require_writable(*impl_);
  if (!impl_->run_id) return;
  auto& s = impl_->st("UPDATE runs SET ended_utc = ?1, status = ?2 WHERE run_id = ?3");
  s.bind(1, utc_now()).bind(2, status).bind(3, impl_->run_id).run();
  s.reset();
  impl_->run_id = 0;
}

void ResultStore::put_environment(const std::string& name, const std::string& file_hash, const std::string& yaml) {
  require_writable(*impl_);
  auto& s = impl_->st("INSERT OR IGNORE INTO environments (name, file_hash, yaml) VALUES (?1, ?2, ?3)");
  s.bind(1, name).bind(2, file_hash).bind(3, yaml).run();
  s.reset();
}

std::unordered_set<std::string> ResultStore::finished_task_ids() const {
  std::unordered_set<std::string> out;
  auto& s = impl_->st("SELECT task_id FROM tasks");
  while (s.step()) out.insert(s.text(0));
  s.reset();
  return out;
}

void ResultStore::mark_started(const std::vector<std::string>& task_ids) {
  require_writable(*impl_);
  if (task_ids.empty()) return;
  Transaction tx(*impl_, true);
  const std::string now = utc_now();
  for (const auto& id : task_ids) {
    auto& s = impl_->st(kUpsertAttempt);
    s.bind(1, id).bind(2, now).run();
  }
  tx.commit();
}

void ResultStore::unmark_started(const std::vector<std::string>& task_ids) {
  require_writable(*impl_);
  if (task_ids.empty()) return;
  Transaction tx(*impl_, true);
  for (const auto& id : task_ids) {
    auto& s = impl_->st("UPDATE attempts SET attempts = attempts - 1 WHERE task_id = ?1");
    s.bind(1, id).run();
  }
  impl_->exec("DELETE FROM attempts WHERE attempts <= 0", "writing the database");
  tx.commit();
}

std::unordered_map<std::string, int> ResultStore::unfinished_attempts() const {
  std::unordered_map<std::string, int> out;
  auto& s = impl_->st(
      "SELECT a.task_id, a.attempts FROM attempts a WHERE NOT EXISTS (SELECT 1 FROM tasks t WHERE t.task_id = a.task_id)");
  while (s.step()) out[s.text(0)] = static_cast<int>(s.integer(1));
  s.reset();
  return out;
}

int ResultStore::attempts(const std::string& task_id) const {
  auto& a = impl_->st(kSelectAttempts);
  a.bind(1, task_id);
  int n = a.step() ? static_cast<int>(a.integer(0)) : 0;
  a.reset();
  auto& t = impl_->st("SELECT attempts FROM tasks WHERE task_id = ?1");
  t.bind(1, task_id);
  if (t.step()) n = std::max(n, static_cast<int>(t.integer(0)));
  t.reset();
  return n;
}

std::size_t ResultStore::write_tasks(const std::vector<TaskRecord>& tasks) {
  require_writable(*impl_);
  if (tasks.empty()) return 0;
  auto& im = *impl_;
  Transaction tx(im, true);
  std::size_t written = 0;
  for (const auto& t : tasks) {
    auto& ex = im.st(kTaskExists);
    ex.bind(1, t.task_id);
    const bool exists = ex.step();
    ex.reset();
    if (exists) continue;
    auto& a = im.st(kSelectAttempts);
    a.bind(1, t.task_id);
    const int started = a.step() ? static_cast<int>(a.integer(0)) : 0;
    a.reset();
    im.insert_task(t, std::max(t.attempts, started));
    im.st(kDeleteAttempts).bind(1, t.task_id).run();
    ++written;
  }
  const std::string now = utc_now();
  im.st(kTouchExperiment).bind(1, now).run();
  if (im.run_id && written) im.st(kCountRun).bind(1, static_cast<std::int64_t>(written)).bind(2, im.run_id).run();
  tx.commit();
  im.meta.updated_utc = now;
  return written;
}

std::vector<RunInfo> ResultStore::runs() const {
  std::vector<RunInfo> out;
  auto& s = impl_->st(
      "SELECT run_id, started_utc, ended_utc, code_version, host, details_json, status, tasks_written FROM runs "
      "ORDER BY run_id");
  while (s.step()) {
    out.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6), s.integer(7)});
    if (!nlohmann::json::accept(out.back().details_json)) s.bad_value(5, "is not valid JSON");
  }
  s.reset();
  return out;
}

std::vector<EnvironmentFile> ResultStore::environments() const {
  std::vector<EnvironmentFile> out;
  auto& s = impl_->st("SELECT name, file_hash, yaml FROM environments ORDER BY name, file_hash");
  while (s.step()) out.push_back({s.text(0), s.text(1), s.text(2)});
  s.reset();
  return out;
}

StoreSummary ResultStore::summary() const {
  auto& im = *impl_;
  Transaction tx(im, false);
  StoreSummary r;
  {
    auto& s = im.st("SELECT status, COUNT(*) FROM tasks GROUP BY status");
    while (s.step()) {
      const auto st = parse_task_status(s.text(0));
      const std::int64_t n = s.integer(1);
      r.tasks += n;
      if (st == TaskStatus::done) r.done += n;
      if (st == TaskStatus::error) r.error += n;
      if (st == TaskStatus::crashed) r.crashed += n;
    }
    s.reset();
  }
  {
    auto& s = im.st("SELECT COUNT(*), COALESCE(SUM(success), 0) FROM episodes");
    if (s.step()) {
      r.episodes = s.integer(0);
      r.successes = s.integer(1);
    }
    s.reset();
  }
  {
    auto& s = im.st("SELECT COUNT(*) FROM traces");
    if (s.step()) r.traces = s.integer(0);
    s.reset();
  }
  r.started_unfinished = static_cast<std::int64_t>(unfinished_attempts().size());
  tx.commit();
  return r;
}

void ResultStore::for_each_task(const std::function<void(const TaskRecord&)>& fn, TaskRead what) const {
  auto& im = *impl_;
  Transaction tx(im, false);
  {
    Stmt cur(im.db, im.path, detail::select_tasks_sql(im.schema, true));  // own cursor: fn may call back into the store
    while (cur.step()) {
      TaskRecord t = Impl::read_task(cur);
      if (what.episodes) im.load_episodes(t);
      if (what.traces) im.load_traces(t);
      fn(t);
    }
  }
  tx.commit();
}

void ResultStore::for_each_episode(const std::function<void(const TaskRecord&, const EpisodeRow&)>& fn) const {
  for_each_task([&fn](const TaskRecord& t) {
    TaskRecord head = t;
    head.episodes.clear();
    for (const auto& e : t.episodes) fn(head, e);
  });
}

std::vector<TaskRecord> ResultStore::tasks(TaskRead what) const {
  std::vector<TaskRecord> out;
  for_each_task([&out](const TaskRecord& t) { out.push_back(t); }, what);
  return out;
}

std::optional<TaskRecord> ResultStore::task(const std::string& task_id, TaskRead what) const {
  auto& im = *impl_;
  Transaction tx(im, false);
  auto& s = im.st(detail::select_tasks_sql(im.schema, false));
  s.bind(1, task_id);
  if (!s.step()) return std::nullopt;
  TaskRecord t = Impl::read_task(s);
  s.reset();
  if (what.episodes) im.load_episodes(t);
  if (what.traces) im.load_traces(t);
  tx.commit();
  return t;
}

std::optional<std::vector<TracePoint>> ResultStore::trace(const std::string& task_id, int repetition) const {
  auto& s = impl_->st(kSelectTrace);
  s.bind(1, task_id).bind(2, repetition);
  if (!s.step()) return std::nullopt;
  auto out = detail::decode_trace(s.blob(1), s.text(0), impl_->path);
  s.reset();
  return out;
}

std::vector<std::pair<std::string, int>> ResultStore::trace_index() const {
  std::vector<std::pair<std::string, int>> out;
  auto& s = impl_->st("SELECT task_id, repetition FROM traces ORDER BY task_id, repetition");
  while (s.step()) out.emplace_back(s.text(0), static_cast<int>(s.integer(1)));
  s.reset();
  return out;
}

}  // namespace deixis::store
