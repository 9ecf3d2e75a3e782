#pragma once
/// Problem files: YAML -> validated ProblemSpec. Strict: unknown keys ("did you mean ..."), wrong
/// types, missing required keys and non-physical values throw InputError naming file, line,
/// column, key path, expected vs found. Node placement of `at` is checked at assembly (model.h).
#include <string>
#include <vector>

#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// One `--set PATH=VALUE` override. PATH is the dotted key path in the problem file (components
/// addressed by name, e.g. `axial_backup_bearings.ABB.stiffness`); VALUE is parsed as YAML.
struct Override {
  std::string path;
  std::string value;
};

/// Parses "PATH=VALUE". Throws InputError when there is no '=' or PATH is empty.
Override ParseOverride(const std::string& text);

/// Loads and validates a problem file, applying overrides first (in order).
ProblemSpec LoadProblem(const std::string& path, const std::vector<Override>& overrides = {});

/// Same from YAML text; `file_label` is used in error messages (e.g. "<inline>").
ProblemSpec LoadProblemFromString(const std::string& yaml,
                                  const std::string& file_label = "<string>",
                                  const std::vector<Override>& overrides = {});

}  // namespace touchdown::sim
