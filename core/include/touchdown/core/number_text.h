#pragma once
/// Numbers as text, the one way every touchdown input and output reads and writes them.
#include <optional>
#include <string>

namespace touchdown {

/// Shortest round-trip text of a double ("0.25", "1e-09").
std::string FormatNumber(double v);
/// The whole text as a double (std::stod: leading blanks, "inf", "nan" accepted); nullopt when
/// it is not a number, has anything after the number, or is out of range.
std::optional<double> ParseNumber(const std::string& text);

}  // namespace touchdown
