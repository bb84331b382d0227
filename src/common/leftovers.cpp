#include "deixis/common/leftovers.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace deixis {

namespace {

bool process_gone(long pid) {
  if (pid == static_cast<long>(::getpid())) return true;  // an earlier process with our PID
  if (pid <= 0 || pid > 0x7fffffffL) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::vector<std::string> remove_stale_temporaries(const std::string& dir, const std::string& base,
                                                  const std::vector<std::string>& kinds) {
  namespace fs = std::filesystem;
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const std::string f = e.path().filename().string();
    for (const auto& kind : kinds) {
      const std::string prefix = "." + base + "." + kind + ".";
      if (f.size() <= prefix.size() || f.compare(0, prefix.size(), prefix) != 0) continue;
      std::string rest = f.substr(prefix.size());
      for (const char* side : {"-wal", "-shm", "-journal"}) {
        const std::string s(side);
        if (rest.size() > s.size() && rest.compare(rest.size() - s.size(), s.size(), s) == 0) {
          rest.resize(rest.size() - s.size());
          break;
        }
      }
      if (rest.empty() || rest.size() > 10 || rest.find_first_not_of("0123456789") != std::string::npos) continue;
      if (!process_gone(std::stol(rest))) continue;
      std::error_code e2;
      if (fs::remove_all(e.path(), e2) > 0 && !e2) removed.push_back(e.path().string());
    }
  }
  return removed;
}

}  // namespace deixis
