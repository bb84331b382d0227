#include "deixis/common/version.hpp"

#include <unistd.h>

namespace deixis {
std::string version() { return DEIXIS_VERSION; }
std::string code_version() { return DEIXIS_GIT_VERSION; }
std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}
}  // namespace deixis
