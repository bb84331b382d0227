#pragma once
// Escaping for the HTML pages. Every id, label and description that comes
// from a YAML file or the database goes through one of these.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace deixis::report {

// HTML text and (double- or single-quoted) attribute values: & < > " '.
std::string html_escape(std::string_view s);

// JSON for an inline <script type="application/json"> block: <, >, & and
// U+2028/U+2029 become \u escapes, so no text can close the block ("</script>")
// or start a comment, and the result is still valid JSON (and JavaScript).
// Invalid UTF-8 is replaced by U+FFFD.
std::string json_for_script(const nlohmann::json& j);

}  // namespace deixis::report
