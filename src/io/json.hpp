#pragma once
// The pieces of JSON fracdem writes (summary.json, calibrate --json): strings escaped, and numbers
// that are always JSON (which has neither nan nor inf: a value that is not finite is null).
#include <string>

namespace fracdem::io {

/// A JSON string literal for s: quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);
/// v with `digits` significant digits (17: it reads back as the same double), or null where v is
/// not finite.
std::string json_number(double v, int digits = 17);

}  // namespace fracdem::io
