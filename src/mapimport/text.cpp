#include "text.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "deixis/common/diagnostic.hpp"

namespace deixis::mapimport {

void fail(const std::string& file, int line, int column, const std::string& message) {
  throw InputError({Diagnostic{file, line, column, "", message}});
}

std::string read_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, 0, 0, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, "cannot open the file");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size > (256ll << 20)) fail(path, 0, 0, "the file is larger than 256 MiB");
  in.seekg(0);
  std::string s(static_cast<size_t>(size), '\0');
  in.read(s.data(), size);
  if (!in) fail(path, 0, 0, "cannot read the file");
  return s;
}

std::vector<std::string> read_lines(const std::string& path) {
  const std::string s = read_bytes(path);
  std::vector<std::string> out;
  size_t b = 0;
  while (b < s.size()) {
    size_t e = s.find('\n', b);
    if (e == std::string::npos) e = s.size();
    std::string l = s.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    out.push_back(std::move(l));
    b = e + 1;
  }
  return out;
}

std::pair<int, int> line_col(const std::string& text, size_t offset) {
  int line = 1, col = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return {line, col};
}

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string(1, c);
  return fmt::format("\\x{:02x}", u);
}

std::string stem_name(const std::string& path) {
  std::string s = std::filesystem::path(path).stem().string();
  // Environment names may not start like a spreadsheet formula nor hold tabs or line breaks.
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = '_';
  if (s.empty() || std::string("=+-@").find(s[0]) != std::string::npos) s = "map_" + s;
  return s;
}

}  // namespace deixis::mapimport
