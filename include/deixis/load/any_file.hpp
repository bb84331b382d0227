#pragma once
// One entry point for `deixis validate` and the catalog test: which format a
// file is, and its check.
#include <string>

#include "deixis/common/diagnostic.hpp"

namespace deixis::load {

enum class FileKind { environment, robot, primitive_catalog, experiment };
const char* to_string(FileKind k);

// By place first (catalog/robots/*.yaml, */primitives.yaml, experiments/*.yaml),
// else by the file's top-level keys; environment when nothing else fits.
FileKind detect_kind(const std::string& path);

struct AnyCheck {
  FileKind kind = FileKind::environment;
  bool ok = false;
  std::string name;     // the environment, robot or experiment name
  std::string summary;  // one line of figures for a table
  Diagnostics problems;
};

// Experiments resolve their names against catalog_dir and environments_dir.
AnyCheck check_any_file(const std::string& path, const std::string& catalog_dir = "catalog",
                        const std::string& environments_dir = "environments");

}  // namespace deixis::load
