#include "touchdown/core/error.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace touchdown {

std::string SourceLocation::ToString() const {
  std::ostringstream s;
  s << (file.empty() ? std::string("<input>") : file);
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  return s.str();
}

namespace {
std::string Compose(const SourceLocation& where, const std::string& key_path,
                    const std::string& expected, const std::string& found,
                    const std::string& hint) {
  std::string m = where.ToString() + ": ";
  if (!key_path.empty()) m += key_path + ": ";
  m += "expected " + expected + ", found " + found;
  if (!hint.empty()) m += ". " + hint;
  return m;
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& key_path,
                       const std::string& expected, const std::string& found,
                       const std::string& hint)
    : std::runtime_error(Compose(where, key_path, expected, found, hint)) {}

IoError::IoError(const std::string& operation, const std::string& path, const std::string& reason)
    : std::runtime_error("cannot " + operation + " '" + path + "'" +
                         (reason.empty() ? "" : ": " + reason)),
      path_(path),
      reason_(reason) {}

void CheckFailed(const char* file, int line, const char* condition, const std::string& message) {
  std::fprintf(stderr, "touchdown internal error at %s:%d: check '%s' failed: %s\n", file, line,
               condition, message.c_str());
  std::abort();
}

}  // namespace touchdown
