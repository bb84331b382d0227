#include "deixis/common/error.hpp"

namespace deixis {

std::string_view to_string(ErrorKind k) {
  switch (k) {
    case ErrorKind::bad_input: return "bad input";
    case ErrorKind::contract_violation: return "contract violation";
    case ErrorKind::io: return "input/output";
  }
  return "?";
}

}  // namespace deixis
