#pragma once
// Strict YAML reading into plain structs with located errors (private to the
// load module: no engine header includes yaml-cpp).
//
// Every problem is collected, not thrown, so a file reports all its problems
// at once. Positions are 1-based; a missing key is reported at its parent map.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "deixis/common/diagnostic.hpp"
#include "deixis/geometry/types.hpp"

namespace deixis::load::detail {

struct Pos {
  int line = 0, column = 0;  // 1-based, 0 = unknown
};
Pos pos_of(const YAML::Node& n);

class Ctx {
 public:
  explicit Ctx(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  void error(Pos p, const std::string& path, std::string msg);
  void error(const YAML::Node& n, const std::string& path, std::string msg) { error(pos_of(n), path, std::move(msg)); }
  Diagnostics& diagnostics() { return diags_; }
  bool failed() const { return !diags_.empty(); }
  // Where each key path was read, so later semantic checks can be located.
  void remember(const std::string& path, const YAML::Node& n) { marks_[path] = pos_of(n); }
  Pos lookup(const std::string& path) const;  // longest known prefix of path
  // Attach positions to path-only diagnostics (from world::validate and friends).
  void add_located(const Diagnostics& d);

 private:
  std::string file_;
  Diagnostics diags_;
  std::map<std::string, Pos> marks_;
};

// Reads the file (errors: missing, unreadable, empty) and parses it after a
// pre-scan for tabs and pathological nesting. Returns the root node, which is a map.
std::optional<YAML::Node> parse_file(Ctx& ctx, const std::string& path);
std::optional<YAML::Node> parse_text(Ctx& ctx, const std::string& text);

class MapReader {
 public:
  MapReader(Ctx& ctx, const YAML::Node& node, std::string path);
  bool ok() const { return ok_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  Ctx& ctx() { return ctx_; }
  std::string child(const std::string& key) const { return path_ + "." + key; }

  // The value under key (marked as read); missing + required reports an error.
  std::optional<YAML::Node> get(const std::string& key, bool required);
  bool has(const std::string& key) const;
  // Reports unknown keys (with a "did you mean" hint) among those never read.
  void finish(const std::vector<std::string>& also_allowed = {});
  // Keys in file order (for maps of user-chosen names, e.g. primitive sets).
  std::vector<std::pair<std::string, YAML::Node>> entries() const;

 private:
  Ctx& ctx_;
  YAML::Node node_;
  std::string path_;
  bool ok_ = false;
  std::set<std::string> read_;
};

std::string describe_type(const YAML::Node& n);
std::optional<double> read_number(Ctx& ctx, const YAML::Node& n, const std::string& path);
std::optional<long long> read_int(Ctx& ctx, const YAML::Node& n, const std::string& path);
std::optional<std::string> read_string(Ctx& ctx, const YAML::Node& n, const std::string& path);
std::optional<bool> read_bool(Ctx& ctx, const YAML::Node& n, const std::string& path);
std::optional<geo::Vec2> read_point(Ctx& ctx, const YAML::Node& n, const std::string& path);
std::optional<geo::Ring> read_ring(Ctx& ctx, const YAML::Node& n, const std::string& path);
// A sequence: calls fn(item, item_path) for each element.
bool read_seq(Ctx& ctx, const YAML::Node& n, const std::string& path,
              const std::function<void(const YAML::Node&, const std::string&)>& fn);
std::optional<std::vector<std::string>> read_string_list(Ctx& ctx, const YAML::Node& n, const std::string& path);

// Convenience on a map: optional/required typed fields.
std::optional<double> number_field(MapReader& m, const std::string& key, bool required);
std::optional<std::string> string_field(MapReader& m, const std::string& key, bool required);

size_t edit_distance(const std::string& a, const std::string& b);
// The first of `known` nearest to `word` by edit distance, if nearer than
// `below`; "" otherwise.
std::string nearest(const std::string& word, const std::vector<std::string>& known, size_t below);
// " (did you mean 'W'?)" for that nearest word, or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& known, size_t below);

}  // namespace deixis::load::detail
