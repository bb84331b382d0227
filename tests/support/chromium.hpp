#pragma once
// Headless Chromium for the page tests: Debian's chromium (scripts/install-deps
// --with browser); DEIXIS_SKIP_BROWSER=1 skips the browser checks on purpose.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace deixis::test {

inline std::string find_chromium() {
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (access(c, X_OK) == 0) return c;
  return "";
}

inline bool browser_skipped() {
  const char* s = std::getenv("DEIXIS_SKIP_BROWSER");
  return s && std::string(s) == "1";
}

// Runs argv (no shell) with stdout to `out_path`; returns the exit status.
inline int run_program(const std::vector<std::string>& args, const std::string& out_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open("/dev/null", O_WRONLY);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::vector<std::string> chromium_args(const std::string& dir, const std::string& tag) {
  return {"/usr/bin/timeout", "180", find_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
          "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
          "--hide-scrollbars", "--user-data-dir=" + dir + "/chrome-" + tag, "--virtual-time-budget=30000"};
}

// The DOM after the page's scripts ran; `url` may carry a #fragment.
inline std::string dump_dom_url(const std::string& dir, const std::string& url, const std::string& tag = "dom") {
  auto args = chromium_args(dir, tag);
  args.push_back("--dump-dom");
  args.push_back(url);
  const std::string out = dir + "/" + tag + ".html";
  if (run_program(args, out) != 0) return "";
  return read_file(out);
}

// An attribute's value on the first element that has it, HTML entities of
// the serialized DOM decoded (&amp; &lt; &gt; &quot; &#10;).
inline std::string dom_attribute(const std::string& dom, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto a = dom.find(key);
  if (a == std::string::npos) return "";
  const auto b = dom.find('"', a + key.size());
  std::string v = dom.substr(a + key.size(), b - a - key.size()), out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != '&') {
      out += v[i];
      continue;
    }
    const auto semi = v.find(';', i);
    const std::string ent = v.substr(i, semi - i + 1);
    out += ent == "&amp;" ? "&" : ent == "&lt;" ? "<" : ent == "&gt;" ? ">" : ent == "&quot;" ? "\"" : ent == "&#10;" ? "\n" : ent;
    i = semi;
  }
  return out;
}

}  // namespace deixis::test
