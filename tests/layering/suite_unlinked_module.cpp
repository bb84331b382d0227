// Must not compile: set up as tests/plan/ is (plan, test support, fixtures),
// a suite cannot reach the loader its fixtures use.
#include "deixis/load/environment_file.hpp"
