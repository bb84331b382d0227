#pragma once
// Where the catalog (primitives.yaml, robots/) and the bundled environments
// are, so that every command works from any folder: --catalog when given;
// else $DEIXIS_CATALOG; else the nearest folder above the environment or
// experiment file (or the working folder) that holds catalog/primitives.yaml;
// else the installed share folder (docs/catalog.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace deixis::app {

// `option` is the command's --catalog (its value is used only when given).
std::string catalog_dir(const CLI::Option* option, const std::string& value, const std::vector<std::string>& near);
// The environments folder beside a catalog folder (else the working folder's).
std::string environments_dir(const std::string& catalog);
// --env: an existing file as given; a bare name (no '/', no .yaml) from the
// environments beside the catalog. UsageError naming the known ones otherwise.
std::string environment_file(const std::string& env, const std::string& catalog);

}  // namespace deixis::app
