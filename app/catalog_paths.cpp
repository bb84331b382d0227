#include "app/catalog_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "app/usage_error.hpp"
#include "deixis/common/names.hpp"

#ifndef DEIXIS_SHARE_DIR
#define DEIXIS_SHARE_DIR "/usr/local/share/deixis"
#endif

namespace deixis::app {

namespace fs = std::filesystem;

namespace {

bool is_catalog(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "primitives.yaml", ec);
}

// The nearest folder at or above `start` that holds catalog/primitives.yaml.
std::string catalog_above(fs::path start) {
  std::error_code ec;
  start = fs::absolute(start, ec);
  for (fs::path p = start; !p.empty(); p = p.parent_path()) {
    if (is_catalog(p / "catalog")) return (p / "catalog").string();
    if (p == p.parent_path()) break;
  }
  return "";
}

bool bare_name(const std::string& s) {
  auto ends = [&](const std::string& x) { return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0; };
  return s.find('/') == std::string::npos && !ends(".yaml") && !ends(".yml");
}

// The working folder's catalog keeps its short relative name (messages name it as before).
std::string shortest(const std::string& found, const std::string& value) {
  std::error_code ec;
  return fs::equivalent(found, value, ec) ? value : found;
}

}  // namespace

std::string catalog_dir(const CLI::Option* option, const std::string& value, const std::vector<std::string>& near) {
  if (option && option->count() > 0) return value;
  if (const char* env = std::getenv("DEIXIS_CATALOG"); env && *env) return env;
  for (const auto& f : near) {
    if (f.empty()) continue;
    std::error_code ec;
    const fs::path p(f);
    if (!fs::exists(p, ec)) continue;
    if (auto c = catalog_above(fs::is_directory(p, ec) ? p : p.parent_path()); !c.empty()) return shortest(c, value);
  }
  if (auto c = catalog_above(fs::current_path()); !c.empty()) return shortest(c, value);
  // Installed: <prefix>/share/deixis beside <prefix>/bin/deixis (a relocated
  // prefix too), else the prefix the build was configured with.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = exe.parent_path().parent_path() / "share" / "deixis" / "catalog";
    if (is_catalog(share)) return share.string();
  }
  if (is_catalog(DEIXIS_SHARE_DIR "/catalog")) return DEIXIS_SHARE_DIR "/catalog";
  return value;  // the default ("catalog"): its loader names what is missing
}

std::string environments_dir(const std::string& catalog) {
  std::error_code ec;
  const fs::path beside = fs::path(catalog).parent_path() / "environments";
  // A catalog without environments beside it (a copied catalog/): the working folder's.
  return !fs::path(catalog).parent_path().empty() && fs::is_directory(beside, ec) ? beside.string() : "environments";
}

std::string environment_file(const std::string& env, const std::string& catalog) {
  std::error_code ec;
  if (fs::is_regular_file(env, ec) || !bare_name(env)) return env;  // a path: its loader names a problem
  const fs::path dir = environments_dir(catalog);
  const fs::path f = dir / (env + ".yaml");
  if (fs::is_regular_file(f, ec)) return f.string();
  if (!fs::is_directory(dir, ec))
    throw UsageError(fmt::format("--env: no environment file '{}', and no catalog with environments/ was found for "
                                 "the name (give --catalog DIR or set DEIXIS_CATALOG; docs/catalog.md)",
                                 env));
  std::vector<std::string> known;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") known.push_back(it->path().stem().string());
  std::sort(known.begin(), known.end());
  throw UsageError(fmt::format("--env: no environment file '{}' and no environment named '{}' in {}{}", env, env,
                               dir.string(), name_hint(env, known)));
}

}  // namespace deixis::app
