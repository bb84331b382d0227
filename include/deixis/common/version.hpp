#pragma once
#include <string>

namespace deixis {
std::string version();       // project version, e.g. 0.1.0
std::string code_version();  // git describe of the build, "unknown" outside git
std::string host_name();
}  // namespace deixis
