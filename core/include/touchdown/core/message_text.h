#pragma once
/// Small text helpers for the messages of input errors and run diagnostics : one definition instead
/// of a copy per source file.
#include <cstdio>
#include <string>
#include <vector>

namespace touchdown {

/// 'text' in single quotes, as the messages quote keys and values.
inline std::string Quote(const std::string& s) { return "'" + s + "'"; }

/// "a, b, c" (empty for no items).
inline std::string JoinList(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}

/// "a, b, c", or "none defined" for no names (the component names a reference may use).
inline std::string JoinNames(const std::vector<std::string>& names) {
  const std::string s = JoinList(names);
  return s.empty() ? "none defined" : s;
}

/// A number with 4 significant digits, for messages.
inline std::string Sig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace touchdown
