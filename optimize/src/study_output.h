#pragma once
// Private: files every study writes besides evaluations.csv.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "touchdown/optimize/study.h"

namespace touchdown::optimize {

/// Writes `j` (indented) to dir/name through a temporary file and a rename (never torn).
/// Nothing when dir is "".
void WriteJsonAtomically(const std::string& dir, const std::string& name, const nlohmann::json& j);
/// Same for text.
void WriteTextAtomically(const std::string& dir, const std::string& name, const std::string& text);
/// A number for JSON: null for NaN / infinity.
nlohmann::json JsonNumber(double v);
/// The names of the scenarios, in order.
std::vector<std::string> ScenarioNames(const StudySpec& study);

}  // namespace touchdown::optimize
