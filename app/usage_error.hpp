#pragma once
// A command line the CLI refuses (exit 2, app/main.cpp). The library's own
// errors are deixis::Error; main.cpp alone turns either into an exit code.
#include <stdexcept>

namespace deixis::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace deixis::app
