#pragma once
#include <string>

namespace deixis {
// The wall clock now in UTC, ISO 8601 to the second: "2026-12-16T19:32:28Z"
// (the store's *_utc columns and the runner's log lines).
std::string utc_now();
}  // namespace deixis
