#pragma once
// INTERNAL to src/store/*.cpp: the SQLite plumbing behind ResultStore.
// Never include it from another module (it pulls in sqlite3.h).
#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "deixis/store/result_store.hpp"

namespace deixis::store {
namespace detail {

inline constexpr std::int32_t kApplicationId = 0x44454958;  // "DEIX" in the file header
// PRAGMA user_version. 2: the trusted-catalog plan columns (plan_budget ...
// plan_accepted). 3: structured failures (failed_command ... goal_distance_m).
// Older files are read (new columns as their defaults) but never written;
// newer files are refused.
inline constexpr int kSchemaVersion = 4;
inline constexpr int kBusyTimeoutMs = 30000;
inline constexpr const char* kTraceFormat = "f64le-v2";     // 8 float64 + 1 int32 per sample (f32le-v1 read too)

std::string describe(int rc);  // an SQLite result code in plain words
// Throws StoreError (NotADeixisDatabase for NOTADB/CORRUPT): "PATH: DOING: words (sqlite: msg)".
[[noreturn]] void fail(sqlite3* db, int rc, const std::string& path, std::string_view doing);

// A prepared statement with bound parameters (1-based) and typed columns (0-based).
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& path, std::string_view sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& bind(int i, std::string_view v);
  Stmt& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Stmt& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Stmt& bind(int i, double v);  // NaN is stored as NULL (SQLite has no NaN) and read back as NaN
  Stmt& bind(int i, std::int64_t v);
  Stmt& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Stmt& bind(int i, bool v) { return bind(i, static_cast<std::int64_t>(v ? 1 : 0)); }
  Stmt& bind_u64(int i, std::uint64_t v);  // counters (< 2^63 in practice)
  Stmt& bind_blob(int i, const std::string& bytes);

  bool step();  // true while a row is available
  void run();   // steps to completion
  void reset();

  // Typed reads check the stored type: a tampered value ('abc' in an INTEGER
  // column) throws NotADeixisDatabase naming the table and column, never reads as 0.
  std::string text(int c) const;
  double real(int c) const;  // NULL -> NaN; an integer is a number too
  std::int64_t integer(int c) const;
  std::string blob(int c) const;
  bool is_null(int c) const;
  // "table 'T', column 'C'" of result column c (its origin in the schema).
  std::string where(int c) const;
  [[noreturn]] void bad_value(int c, std::string_view why) const;

 private:
  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* s_ = nullptr;
  std::string sql_;
};

// Files: every SQLite file of a database, a hidden temporary name beside a
// target, and moving a finished temporary database into place without ever
// replacing a file (returns false, tmp removed, when `path` appeared meanwhile).
void remove_db_files(const std::string& path);
std::string temp_beside(const std::string& path, const char* what);
bool link_into_place(const std::string& tmp, const std::string& path);

// One column of the tasks (or episodes) table, declared once: the CREATE TABLE
// text, the INSERT binds and the SELECT reads are all generated from these
// lists (result_store.cpp), so they cannot drift apart.
struct TaskColumn {
  const char* name;
  const char* decl;       // SQL type and constraints
  int since;              // schema version that added the column
  const char* old_value;  // SQL read in its place from a file of an older schema
  void (*bind)(Stmt& s, int i, const TaskRecord& t, int attempts);
  void (*read)(const Stmt& s, int c, TaskRecord& t);
};
struct EpisodeColumn {
  const char* name;
  const char* decl;
  int since;
  const char* old_value;
  void (*bind)(Stmt& s, int i, const std::string& task_id, const EpisodeRow& e);
  void (*read)(const Stmt& s, int c, EpisodeRow& e);  // throws std::invalid_argument on a bad value
};
std::span<const TaskColumn> task_columns();
std::span<const EpisodeColumn> episode_columns();  // without task_id's read (the caller has it)
// Generated SQL (stable addresses: the statement cache is keyed by them).
const std::string& create_tasks_sql();
const std::string& create_episodes_sql();
const char* insert_task_sql();
const char* insert_episode_sql();
const char* select_tasks_sql(int schema, bool ordered);  // ordered: all tasks by identity; else WHERE task_id = ?1
const char* select_episodes_sql(int schema);           // WHERE task_id = ?1 ORDER BY repetition

std::string encode_trace(const std::vector<TracePoint>& samples);
std::vector<TracePoint> decode_trace(const std::string& blob, const std::string& format, const std::string& path);

}  // namespace detail

struct ResultStore::Impl {
  sqlite3* db = nullptr;
  std::string path;
  bool read_only = false;
  int schema = detail::kSchemaVersion;  // of the file (PRAGMA user_version)
  ExperimentMeta meta;
  std::int64_t run_id = 0;

  ~Impl();
  // A cached statement, reset and ready to bind. Not for cursors that call out
  // to user code while open (use a fresh detail::Stmt for those).
  detail::Stmt& st(const char* sql);
  void exec(const char* sql, std::string_view doing);
  bool in_transaction() const { return sqlite3_get_autocommit(db) == 0; }

  void insert_task(const TaskRecord& t, int attempts);  // inside a transaction
  static TaskRecord read_task(const detail::Stmt& s);   // a row of detail::task_columns()
  void load_episodes(TaskRecord& t);
  void load_traces(TaskRecord& t);
  void load_meta();

 private:
  std::unordered_map<const char*, std::unique_ptr<detail::Stmt>> stmts_;
};

// A write (BEGIN IMMEDIATE) or read (BEGIN) transaction, rolled back unless committed.
// A nested use inside an open transaction does nothing.
class Transaction {
 public:
  Transaction(ResultStore::Impl& im, bool write);
  ~Transaction();
  void commit();

 private:
  ResultStore::Impl& im_;
  bool owns_ = false;
};

// The merge code's way into a store's internals.
struct MergeAccess {
  static ResultStore::Impl& impl(ResultStore& s) { return *s.impl_; }
  static const ResultStore::Impl& impl(const ResultStore& s) { return *s.impl_; }
  // Creates a fresh database at `path` (which must not exist) holding `meta`
  // as is; its messages name `shown` (the file the user asked for).
  static ResultStore create_at(const std::string& path, const ExperimentMeta& meta, const std::string& shown);
};

}  // namespace deixis::store
