#pragma once
/// Content keys of simulations: a SHA-1 of the text that fixes a result (the code version and
/// the effective problem), so equal keys give equal results.
#include <string>

namespace touchdown::eval {

/// The code version that enters every key ("touchdown <version> <git commit>").
const std::string& CodeVersion();

/// Hex SHA-1 of `text` (40 characters; Boost.Uuid's SHA-1).
std::string ContentHash(const std::string& text);

}  // namespace touchdown::eval
