#pragma once
// RFC 4180 CSV fields: quoted when they hold a comma, quote, CR or LF.
#include <string>
#include <string_view>
#include <vector>

namespace deixis {

std::string csv_field(std::string_view s);
std::string csv_row(const std::vector<std::string>& fields);  // with trailing "\n"
// Shortest text that reads back to the same double (locale-independent).
std::string num(double v);

}  // namespace deixis
