#include "yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include "deixis/common/files.hpp"

namespace deixis::load::detail {

namespace {
constexpr int kMaxFlowDepth = 64;      // [[[[...: yaml-cpp recurses per level
constexpr int kMaxIndentColumn = 400;  // deep block nesting needs deep indentation
constexpr size_t kMaxFileBytes = 64u << 20;
// The tree as the readers walk it, aliases expanded: deeper than the prescan
// allows written out means an alias inside the node it names (a cycle).
constexpr int kMaxTreeDepth = 2 * kMaxIndentColumn;
}  // namespace

Pos pos_of(const YAML::Node& n) {
  if (!n.IsDefined()) return {};
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void Ctx::error(Pos p, const std::string& path, std::string msg) {
  diags_.push_back({file_, p.line, p.column, path, std::move(msg)});
}

Pos Ctx::lookup(const std::string& path) const {
  std::string p = path;
  while (!p.empty()) {
    auto it = marks_.find(p);
    if (it != marks_.end()) return it->second;
    const size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) break;
    p.resize(cut);
  }
  auto it = marks_.find("$");
  return it != marks_.end() ? it->second : Pos{1, 1};
}

void Ctx::add_located(const Diagnostics& d) {
  for (const auto& x : d) error(lookup(x.path), x.path, x.message);
}

namespace {
bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) n = 0, cp = c;
    else if ((c & 0xE0) == 0xC0) n = 1, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) n = 2, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) n = 3, cp = c & 0x07;
    else return false;
    if (i + n >= s.size()) return false;  // truncated sequence
    for (size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and values beyond U+10FFFF are invalid.
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

// Long (about 140 lines): one character-level state machine (indentation,
// quotes, flow nesting, comments, block scalars); its states do not split
// into independent pieces. Fuzzed (fuzz/, tests/load/fuzz_findings_test.cpp).
// Tabs in indentation and runaway nesting are reported before yaml-cpp sees the text.
bool prescan(Ctx& ctx, const std::string& text) {
  int line = 1, col = 1, depth = 0;
  bool at_indent = true, in_prefix = true, in_comment = false;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      col = 1;
      at_indent = in_prefix = true;
      in_comment = false;
      if (quote == '\'') {}  // multi-line single-quoted scalars continue
      continue;
    }
    if (c == '\0') {
      ctx.error({line, col}, "$", "file contains a NUL byte: not a text YAML file");
      return false;
    }
    if (at_indent && c == '\t') {
      ctx.error({line, col}, "$", "tab character in indentation: YAML indents with spaces");
      return false;
    }
    if (at_indent && c != ' ') at_indent = false;
    if (in_prefix && c != ' ') {
      // Block indicators (`- - - x`, `? `) nest like indentation does, on one line.
      const char next = i + 1 < text.size() ? text[i + 1] : '\n';
      const bool indicator = (c == '-' || c == '?' || c == ':') && (next == ' ' || next == '\n' || next == '\r');
      if (col > kMaxIndentColumn) {
        ctx.error({line, col}, "$", fmt::format("nesting too deep (indented {} columns)", col - 1));
        return false;
      }
      if (!indicator) in_prefix = false;
    }
    if (!in_comment) {
      if (quote) {
        if (c == quote) quote = 0;
        else if (c == '\\' && quote == '"') ++i, ++col;
      } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
        in_comment = true;
      } else if ((c == '"' || c == '\'') && (i == 0 || std::string_view(" [{,:-\n").find(text[i - 1]) != std::string_view::npos)) {
        quote = c;
      } else if (c == '[' || c == '{') {
        if (++depth > kMaxFlowDepth) {
          ctx.error({line, col}, "$", fmt::format("nesting too deep (more than {} levels)", kMaxFlowDepth));
          return false;
        }
      } else if (c == ']' || c == '}') {
        depth = std::max(0, depth - 1);
      }
    }
    ++col;
  }
  return true;
}
// Walks every document's events without building nodes: LoadAll's loop with
// a progress check.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& m) override { start = m, first = {}, events = 0, null = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m, true); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { note(m, false); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(m, false);
  }
  void OnMapEnd() override {}

  YAML::Mark start, first;  // where the document starts, and its first node
  int events = 0;
  bool null = true;  // the document is one null node

 private:
  void note(const YAML::Mark& m, bool is_null) {
    if (events++ == 0) first = m, null = is_null;
    else null = false;
  }
};

Pos pos_of_mark(const YAML::Mark& m) {
  return {m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1};
}

// True (and reported) when a document after the first has content, or when
// the parser stops making progress (a stray token it never consumes).
bool later_documents(Ctx& ctx, const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter docs;
  int previous_start = -1;
  for (int n = 0; parser.HandleNextDocument(docs); ++n) {
    if (docs.start.pos == previous_start) {
      const char c = docs.start.pos >= 0 && static_cast<size_t>(docs.start.pos) < text.size() ? text[docs.start.pos] : '?';
      ctx.error(pos_of_mark(docs.start), "$",
                fmt::format("malformed YAML: unexpected '{}' outside a [list] or {{mapping}}", c));
      return true;
    }
    previous_start = docs.start.pos;
    if (n > 0 && !docs.null) {
      ctx.error(pos_of_mark(docs.first), "$", "a second YAML document ('---'): a file holds exactly one");
      return true;
    }
  }
  return false;
}

// Aliases (*name) repeat a node without copying it, so a short file can name a
// node millions of times (nested aliases double per level) or contain itself.
// Readers walk the tree with aliases expanded: bound that walk by the file's size.
class ExpansionCheck {
 public:
  ExpansionCheck(Ctx& ctx, size_t budget) : ctx_(ctx), budget_(budget) {}
  bool walk(const YAML::Node& n, int depth) {
    if (depth >= kMaxTreeDepth && (n.IsSequence() || n.IsMap())) {
      ctx_.error(n, "$", fmt::format("nesting deeper than {} levels through aliases: an alias inside the node it names?",
                                     kMaxTreeDepth));
      return false;
    }
    if (++visited_ > budget_) {
      ctx_.error(n, "$", fmt::format("aliases expand this file to more than {} nodes: write the repeated parts out "
                                     "or alias fewer of them", budget_));
      return false;
    }
    if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it)
        if (!walk(*it, depth + 1)) return false;
    } else if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it)
        if (!walk(it->first, depth + 1) || !walk(it->second, depth + 1)) return false;
    }
    return true;
  }

 private:
  Ctx& ctx_;
  size_t budget_;
  size_t visited_ = 0;
};
}  // namespace

std::optional<YAML::Node> parse_text(Ctx& ctx, const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    ctx.error({1, 1}, "$", "file is empty");
    return std::nullopt;
  }
  if (!prescan(ctx, text)) return std::nullopt;
  YAML::Node root;
  try {
    // Not YAML::LoadAll: it loops forever on a ',' that starts a document (yaml-cpp
    // 0.7, issue #1040). Load reads the first document only; the others are only
    // counted, and must be empty ('---' alone).
    if (later_documents(ctx, text)) return std::nullopt;
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ctx.error({e.mark.line >= 0 ? e.mark.line + 1 : 1, e.mark.column >= 0 ? e.mark.column + 1 : 1}, "$",
              fmt::format("malformed YAML: {}", e.msg));
    return std::nullopt;
  } catch (const std::exception& e) {
    ctx.error({1, 1}, "$", fmt::format("malformed YAML: {}", e.what()));
    return std::nullopt;
  }
  if (root.IsNull() || !root.IsDefined()) {
    ctx.error({1, 1}, "$", "file is empty (only comments)");
    return std::nullopt;
  }
  if (!root.IsMap()) {
    ctx.error(root, "$", fmt::format("expected a mapping at the top level, got {}", describe_type(root)));
    return std::nullopt;
  }
  // Written out, a node takes at least a character or two: far more nodes than
  // characters can only come from aliases.
  if (!ExpansionCheck(ctx, std::max<size_t>(100000, 4 * text.size())).walk(root, 0)) return std::nullopt;
  ctx.remember("$", root);
  return root;
}

std::optional<YAML::Node> parse_file(Ctx& ctx, const std::string& path) {
  // File-level problems keep the FILE:LINE:COL: $: shape too, so every line parses alike.
  constexpr Pos kFileStart{1, 1};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    ctx.error(kFileStart, "$", "no such file");
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    ctx.error(kFileStart, "$", "is a directory, not a YAML file");
    return std::nullopt;
  }
  if (const auto why = not_a_regular_file(path); !why.empty()) {
    ctx.error(kFileStart, "$", why);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ctx.error(kFileStart, "$", "cannot open file for reading");
    return std::nullopt;
  }
  // Read at most one byte past the limit: /dev/zero or a pipe must not exhaust memory.
  std::string text;
  char buf[1 << 16];
  while (text.size() <= kMaxFileBytes && in.read(buf, sizeof buf).gcount() > 0)
    text.append(buf, static_cast<size_t>(in.gcount()));
  if (in.bad()) {
    ctx.error(kFileStart, "$", "cannot read file");
    return std::nullopt;
  }
  if (text.size() > kMaxFileBytes) {
    ctx.error(kFileStart, "$", fmt::format("file is too large (more than {} bytes)", kMaxFileBytes));
    return std::nullopt;
  }
  return parse_text(ctx, text);
}

std::string describe_type(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return n.Tag() == "!" ? fmt::format("the string \"{}\"", n.Scalar())
                                                       : fmt::format("'{}'", n.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

MapReader::MapReader(Ctx& ctx, const YAML::Node& node, std::string path)
    : ctx_(ctx), node_(node), path_(std::move(path)) {
  if (!node.IsMap()) {
    ctx_.error(node, path_, fmt::format("expected a mapping, got {}", describe_type(node)));
    return;
  }
  ok_ = true;
  ctx_.remember(path_, node);
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      ctx_.error(it->first, path_, "keys must be plain strings");
      continue;
    }
    const std::string k = it->first.Scalar();
    // yaml-cpp keeps duplicate keys silently; the later one would be ignored.
    if (!seen.insert(k).second) ctx_.error(it->first, child(k), fmt::format("duplicate key '{}'", k));
  }
}

bool MapReader::has(const std::string& key) const {
  if (!ok_) return false;
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

std::optional<YAML::Node> MapReader::get(const std::string& key, bool required) {
  if (!ok_) return std::nullopt;
  read_.insert(key);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      ctx_.remember(child(key), it->second.IsNull() ? it->first : it->second);
      if (it->second.IsNull() && required) {
        ctx_.error(it->first, child(key), fmt::format("'{}' has no value", key));
        return std::nullopt;
      }
      if (it->second.IsNull()) return std::nullopt;
      return it->second;
    }
  }
  if (required) ctx_.error(node_, child(key), fmt::format("missing required key '{}'", key));
  return std::nullopt;
}

void MapReader::finish(const std::vector<std::string>& also_allowed) {
  if (!ok_) return;
  std::vector<std::string> known(read_.begin(), read_.end());
  known.insert(known.end(), also_allowed.begin(), also_allowed.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string k = it->first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string msg = fmt::format("unknown key '{}'", k);
    if (const auto hint = did_you_mean(k, known, 3); !hint.empty()) msg += hint;
    else {
      std::vector<std::string> sorted = known;
      std::sort(sorted.begin(), sorted.end());
      msg += " (known keys: ";
      for (size_t i = 0; i < sorted.size(); ++i) msg += (i ? ", " : "") + sorted[i];
      msg += ")";
    }
    ctx_.error(it->first, child(k), msg);
  }
}

std::vector<std::pair<std::string, YAML::Node>> MapReader::entries() const {
  std::vector<std::pair<std::string, YAML::Node>> out;
  if (!ok_) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar()) out.emplace_back(it->first.Scalar(), it->second);
  return out;
}

std::optional<double> read_number(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) {
    ctx.error(n, path, fmt::format("expected a number, got {}", describe_type(n)));
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") {
    ctx.error(n, path, fmt::format("expected a number, got the quoted string \"{}\"", s));
    return std::nullopt;
  }
  std::string low;
  for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* bad : {".nan", "nan", ".inf", "+.inf", "-.inf", "inf", "+inf", "-inf", "infinity", "-infinity"})
    if (low == bad) {
      ctx.error(n, path, fmt::format("'{}' is not a finite number", s));
      return std::nullopt;
    }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || std::isspace(static_cast<unsigned char>(s[0]))) {
    ctx.error(n, path, fmt::format("expected a number, got '{}'", s));
    return std::nullopt;
  }
  if (!std::isfinite(v) || errno == ERANGE) {
    if (!std::isfinite(v) || std::abs(v) > 1.0) {
      ctx.error(n, path, fmt::format("'{}' is not a finite number (out of range)", s));
      return std::nullopt;
    }
  }
  return v;
}

std::optional<long long> read_int(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  auto v = read_number(ctx, n, path);
  if (!v) return std::nullopt;
  if (std::floor(*v) != *v || std::abs(*v) > 9.0e15) {
    ctx.error(n, path, fmt::format("expected a whole number, got '{}'", n.Scalar()));
    return std::nullopt;
  }
  return static_cast<long long>(*v);
}

std::optional<std::string> read_string(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) {
    ctx.error(n, path, fmt::format("expected a string, got {}", describe_type(n)));
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  for (unsigned char c : s)
    if (c < 0x20 && c != '\n' && c != '\t') {
      ctx.error(n, path, "string contains a control character");
      return std::nullopt;
    }
  // Names and labels end up in SVG, HTML and CSV: they must be valid UTF-8.
  if (!valid_utf8(s)) {
    ctx.error(n, path, "string is not valid UTF-8");
    return std::nullopt;
  }
  return s;
}

std::optional<bool> read_bool(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar() && n.Tag() != "!") {
    if (n.Scalar() == "true") return true;
    if (n.Scalar() == "false") return false;
  }
  ctx.error(n, path, fmt::format("expected true or false, got {}", describe_type(n)));
  return std::nullopt;
}

std::optional<geo::Vec2> read_point(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() != 2) {
    ctx.error(n, path, fmt::format("expected a point [x, y], got {}",
                                   n.IsSequence() ? fmt::format("a list of {} items", n.size()) : describe_type(n)));
    return std::nullopt;
  }
  auto x = read_number(ctx, n[0], path + "[0]");
  auto y = read_number(ctx, n[1], path + "[1]");
  if (!x || !y) return std::nullopt;
  return geo::Vec2(*x, *y);
}

std::optional<geo::Ring> read_ring(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence()) {
    ctx.error(n, path, fmt::format("expected a polygon (a list of [x, y] points), got {}", describe_type(n)));
    return std::nullopt;
  }
  geo::Ring r;
  bool ok = true;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", path, i);
    ctx.remember(p, n[i]);
    auto pt = read_point(ctx, n[i], p);
    if (pt) r.push_back(*pt);
    else ok = false;
  }
  if (!ok) return std::nullopt;
  if (r.size() < 3) {
    ctx.error(n, path, fmt::format("a polygon needs at least 3 vertices, got {}", r.size()));
    return std::nullopt;
  }
  // A closed ring (last == first) is accepted and opened.
  if (r.size() > 3 && r.front() == r.back()) r.pop_back();
  return r;
}

bool read_seq(Ctx& ctx, const YAML::Node& n, const std::string& path,
              const std::function<void(const YAML::Node&, const std::string&)>& fn) {
  if (!n.IsSequence()) {
    ctx.error(n, path, fmt::format("expected a list, got {}", describe_type(n)));
    return false;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", path, i);
    ctx.remember(p, n[i]);
    fn(n[i], p);
  }
  return true;
}

std::optional<std::vector<std::string>> read_string_list(Ctx& ctx, const YAML::Node& n, const std::string& path) {
  std::vector<std::string> out;
  bool ok = true;
  if (!read_seq(ctx, n, path, [&](const YAML::Node& item, const std::string& p) {
        auto s = read_string(ctx, item, p);
        if (s) out.push_back(*s);
        else ok = false;
      }))
    return std::nullopt;
  if (!ok) return std::nullopt;
  return out;
}

std::optional<double> number_field(MapReader& m, const std::string& key, bool required) {
  auto n = m.get(key, required);
  if (!n) return std::nullopt;
  return read_number(m.ctx(), *n, m.child(key));
}

std::optional<std::string> string_field(MapReader& m, const std::string& key, bool required) {
  auto n = m.get(key, required);
  if (!n) return std::nullopt;
  return read_string(m.ctx(), *n, m.child(key));
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& known, size_t below) {
  std::string best;
  for (const auto& k : known) {
    const size_t d = edit_distance(word, k);
    if (d < below) below = d, best = k;
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known, size_t below) {
  const std::string best = nearest(word, known, below);
  return best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best);
}

}  // namespace deixis::load::detail
