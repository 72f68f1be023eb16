/// @file
/// JSON output of the simulator's files (nlohmann/json, RFC 8259): numbers with the digits
/// the CSV files keep, null for NaN and infinities, text always valid UTF-8.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace auvlos::sim {

/// `v` rounded to 9 significant digits; null when it is not finite.
nlohmann::ordered_json jsonNumber(double v);

/// The document, indented by 2, with a final newline; invalid UTF-8 in strings is written
/// as U+FFFD, so the text is valid JSON whatever the strings held.
std::string jsonText(const nlohmann::ordered_json& j);

}  // namespace auvlos::sim
