#pragma once
/// Error tiers (after Drake): bad user input throws InputError with a message that says where
/// (file:line:column, key path), what was expected, what was found, and a hint; broken internal
/// invariants abort loudly through TD_CHECK.
#include <stdexcept>
#include <string>

namespace touchdown {

/// Where a value came from in a problem file. line/column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;              ///< problem file path as given ("" for strings / --set)
  int line = 0;                  ///< 1-based line, 0 if unknown
  int column = 0;                ///< 1-based column, 0 if unknown
  std::string ToString() const;  ///< "file:line:col" (omits unknown parts)
};

/// Bad user input (problem file, --set override, study file, CLI argument). Exit status 2.
class InputError : public std::runtime_error {
 public:
  /// `where` + `key_path`: expected <expected>, found <found>. <hint>
  InputError(const SourceLocation& where, const std::string& key_path, const std::string& expected,
             const std::string& found, const std::string& hint = "");
  /// Free-form message (already complete).
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A file or directory that cannot be read or written (a full or read-only disk, a missing or
/// unwritable directory, a path that names a file). Exit status 1 for output, 2 for input files
/// the user named. what(): "cannot <operation> '<path>': <reason>".
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& operation, const std::string& path, const std::string& reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

[[noreturn]] void CheckFailed(const char* file, int line, const char* condition,
                              const std::string& message);

}  // namespace touchdown

/// Internal invariant: aborts with file/line and message when violated (never for user input).
#define TD_CHECK(cond, msg)                                                  \
  do {                                                                       \
    if (!(cond)) ::touchdown::CheckFailed(__FILE__, __LINE__, #cond, (msg)); \
  } while (0)
