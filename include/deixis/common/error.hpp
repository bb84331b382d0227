#pragma once
// The library's errors, by kind. The library says what went wrong in its own
// terms (never a CLI flag); app/main.cpp alone maps kinds to exit codes.
#include <stdexcept>
#include <string>
#include <string_view>

namespace deixis {

enum class ErrorKind {
  bad_input,           // a value the caller passed is refused (a name, a path, a number out of range)
  contract_violation,  // the caller broke a precondition the library documents: a bug upstream
  io,                  // a file or database could not be read or written
};
std::string_view to_string(ErrorKind k);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// Shorthands for the throw sites.
inline Error bad_input(const std::string& what) { return Error(ErrorKind::bad_input, what); }
inline Error contract_violation(const std::string& what) { return Error(ErrorKind::contract_violation, what); }

}  // namespace deixis
