#pragma once
/// Fixtures of the study tests: temporary directories and files (the spin-down rotor is in
/// util/spec_builders.h).
#include <string>

#include "util/spec_builders.h"

namespace touchdown::testing {

/// A fresh, empty directory under the system temp dir named after `name` and the process id
/// (removed first), so that parallel test processes do not share it.
std::string FreshTempDir(const std::string& name);

/// Writes `text` to dir/name and returns the path.
std::string WriteTextFile(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace touchdown::testing
