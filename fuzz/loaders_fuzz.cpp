// libFuzzer target over the four YAML loaders (docs/fuzzing.md).
//
// Every input goes through all four loaders from memory (environment, robot,
// primitive catalog, experiment) and once from a file through check_any_file
// (as `deixis validate` reads it), so any text is tried as every format and a
// crashing input is a plain YAML file that reproduces with `deixis validate`. A finding is anything but a
// clean answer: a crash or sanitizer report (by the runtime), a leak, a hang
// (-timeout), or an abort() below when a loader breaks its contract:
//   - check_* never throws for bad input;
//   - a result is valid exactly when there are no problems;
//   - every problem is located: a file, line >= 1, column >= 1, a $ key path
//     and a message;
//   - what the environment loader accepts, the engine can index (world::World).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

#include "deixis/load/any_file.hpp"
#include "deixis/load/environment_file.hpp"
#include "deixis/load/experiment_file.hpp"
#include "deixis/load/primitives_file.hpp"
#include "deixis/load/robot_file.hpp"
#include "deixis/world/world.hpp"

namespace {

using namespace deixis;

std::string g_input_file;  // per process: the input as a file, for check_any_file
load::ExperimentOptions g_opt;

[[noreturn]] void finding(const char* loader, const std::string& what) {
  std::fprintf(stderr, "\n==deixis-fuzz== %s loader: %s\n", loader, what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check_problems(const char* loader, bool valid, const Diagnostics& problems) {
  if (valid && !problems.empty()) finding(loader, "valid result with problems:\n" + join_lines(problems));
  if (!valid && problems.empty()) finding(loader, "invalid result without a problem");
  for (const auto& p : problems) {
    if (p.file.empty() || p.line < 1 || p.column < 1 || p.path.empty() || p.path[0] != '$' || p.message.empty())
      finding(loader, "un-located or empty problem: '" + p.str() + "'");
  }
}

template <class F>
auto guarded(const char* loader, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    finding(loader, std::string("exception escaped (") + typeid(e).name() + "): " + e.what());
  } catch (...) {
    finding(loader, "non-std exception escaped");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Experiments resolve bare names against ROOT/catalog and ROOT/environments,
  // globs (`environments/*.yaml`) against the working folder: scripts/fuzz runs
  // in a copy of the checkout's catalog and environments (ROOT).
  const char* root = std::getenv("DEIXIS_FUZZ_ROOT");
  const std::string base = root ? root : DEIXIS_SOURCE_DIR;
  g_opt.catalog_dir = base + "/catalog";
  g_opt.environments_dir = base + "/environments";
  const char* tmp = std::getenv("TMPDIR");
  const auto dir = std::filesystem::path(tmp ? tmp : "/tmp") / ("deixis-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  g_input_file = (dir / "input.yaml").string();
  static const std::filesystem::path cleanup_dir = dir;
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(cleanup_dir, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.yaml";

  const auto env = guarded("environment", [&] { return load::check_environment_text(text, name); });
  check_problems("environment", env.env.has_value(), env.problems);
  if (env.env) guarded("environment (World)", [&] { return world::World(*env.env).walls().cell_size(); });

  const auto robot = guarded("robot", [&] { return load::check_robot_text(text, name); });
  check_problems("robot", robot.robot.has_value(), robot.problems);

  const auto cat = guarded("primitive catalog", [&] { return load::check_primitive_catalog_text(text, name); });
  check_problems("primitive catalog", cat.catalog.has_value(), cat.problems);

  const auto exp = guarded("experiment", [&] { return load::check_experiment_text(text, name, g_opt); });
  check_problems("experiment", exp.spec.has_value(), exp.problems);

  // From a file: detect_kind and the file reader.
  {
    std::ofstream out(g_input_file, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  const auto any = guarded("any file", [&] { return load::check_any_file(g_input_file, g_opt.catalog_dir, g_opt.environments_dir); });
  check_problems("any file", any.ok, any.problems);
  return 0;
}
