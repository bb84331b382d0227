#pragma once
// environments/NAME.yaml -> world::Environment (format: docs/environment-format.md).
#include <optional>
#include <string>

#include "deixis/common/diagnostic.hpp"
#include "deixis/world/environment.hpp"
#include "deixis/world/validate.hpp"

namespace deixis::load {

struct EnvironmentCheck {
  std::optional<world::Environment> env;  // set when the file is valid
  Diagnostics problems;                   // every problem, located
};

// Never throws for bad input; reports all problems of the file.
EnvironmentCheck check_environment_file(const std::string& path, const world::ValidationOptions& opt = {});
EnvironmentCheck check_environment_text(const std::string& text, const std::string& display_name,
                                        const world::ValidationOptions& opt = {});

// Throws InputError with every problem when the file is invalid.
world::Environment load_environment(const std::string& path, const world::ValidationOptions& opt = {});

}  // namespace deixis::load
