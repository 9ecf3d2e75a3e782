#pragma once
/// Problem files: YAML -> validated ProblemSpec. Strict: unknown keys ("did you mean ..."), wrong
/// types, missing required keys and non-physical values throw InputError naming file, line,
/// column, key path, expected vs found. Node placement of `at` is checked at assembly (model.h).
#include <string>
#include <vector>

#include "touchdown/core/override.h"
#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// Loads and validates a problem file, applying overrides first (in order).
ProblemSpec LoadProblem(const std::string& path, const std::vector<Override>& overrides = {});

/// Same from YAML text; `file_label` is used in error messages (e.g. "<inline>").
ProblemSpec LoadProblemFromString(const std::string& yaml,
                                  const std::string& file_label = "<string>",
                                  const std::vector<Override>& overrides = {});

}  // namespace touchdown::sim
