#pragma once
// ValidateProblem's checks as a list (private to the sim library): the loader maps each finding's
// key path back to file:line:col, the public ValidateProblem throws the first one.
#include <functional>
#include <string>
#include <vector>

#include "touchdown/core/error.h"
#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// One failed check.
struct ProblemFinding {
  SourceLocation where;  ///< best known location (the component's, else the file)
  std::string path;      ///< key path, e.g. "rotor.shaft[1].id"
  std::string expected;
  std::string found;
  std::string hint;
  bool warning = false;  ///< a plausibility warning (the problem still loads), `hint` = sentence
  InputError ToError() const { return InputError(where, path, expected, found, hint); }
};

/// Every check of ValidateProblem, in file order (errors and warnings); no errors = valid.
std::vector<ProblemFinding> CheckProblem(const ProblemSpec& spec);

/// Tolerance of a component position `at` at the rotor's ends, relative to the rotor length.
constexpr double kPositionTolerance = 1e-9;

/// Largest number of beam elements in the whole rotor: the assembly is dense, O(n^3) in the
/// 4 (elements + 1) degrees of freedom (turbo_2400kg refined: 250 elements 1.5 s of CPU, 500
/// 13.9 s and 272 MB; 1200 took 277 s wall). docs/problem-format.md, "The element cap".
constexpr long kMaxRotorElements = 500;

}  // namespace touchdown::sim
