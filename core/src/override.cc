#include "touchdown/core/override.h"

#include <algorithm>
#include <cctype>

#include "touchdown/core/error.h"
#include "touchdown/core/message_text.h"

namespace touchdown {

Override ParseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  std::string path = eq == std::string::npos ? "" : text.substr(0, eq);
  const auto not_space = [](unsigned char c) { return std::isspace(c) == 0; };
  path.erase(path.begin(), std::find_if(path.begin(), path.end(), not_space));
  path.erase(std::find_if(path.rbegin(), path.rend(), not_space).base(), path.end());
  if (path.empty()) {
    SourceLocation where;
    where.file = "--set";
    throw InputError(where, "", "PATH=VALUE (e.g. backup_bearings.BB1.friction=0.2)", Quote(text));
  }
  return {path, text.substr(eq + 1)};
}

}  // namespace touchdown
