#pragma once
// ValidateProblem's checks as a list (private to the sim library): the loader maps each finding's
// key path back to file:line:col, the public ValidateProblem throws the first one.
#include <functional>
#include <string>
#include <vector>

#include "touchdown/sim/error.h"
#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// One failed check.
struct ProblemFinding {
  SourceLocation where;  ///< best known location (the component's, else the file)
  std::string path;      ///< key path, e.g. "rotor.shaft[1].id"
  std::string expected;
  std::string found;
  std::string hint;
  InputError ToError() const { return InputError(where, path, expected, found, hint); }
};

/// Every check of ValidateProblem, in file order; empty = valid.
std::vector<ProblemFinding> CheckProblem(const ProblemSpec& spec);

}  // namespace touchdown::sim
