#pragma once
// A problem in the user's input, with where it is: FILE:LINE:COL: message.
#include <cstddef>
#include <string>
#include <vector>

namespace fracdem::io {

struct Location {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
  Location() = default;
  Location(std::string f, int l, int c) : file(std::move(f)), line(l), column(c) {}
};

struct Diagnostic {
  Location where;
  std::string message;  // what is wrong (and what would be right)
  std::string key;      // the field's path where the check knows it ("insert[0].count"), or empty
  Diagnostic() = default;
  Diagnostic(Location w, std::string m, std::string k = {})
      : where(std::move(w)), message(std::move(m)), key(std::move(k)) {}
};

/// The most problems listed for one input (a file wrong throughout: the first few say it); a
/// last line says how many more there are.
inline constexpr std::size_t kMaxProblems = 20;

/// "FILE:LINE:COL: message" (or "FILE: message" without a position).
std::string format(const Diagnostic& d);

/// Thrown by loaders for input that cannot be used: all diagnostics found, in order.
struct InputError {
  std::vector<Diagnostic> diagnostics;
};

/// An InputError with one diagnostic.
inline InputError input_error(Location where, std::string message) {
  InputError e;
  e.diagnostics.push_back(Diagnostic{std::move(where), std::move(message)});
  return e;
}

}  // namespace fracdem::io
