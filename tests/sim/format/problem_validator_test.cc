#include <string>

#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

constexpr const char* kProblem = R"(rotor:
  shaft:
    - {length: 0.5, od: 0.1, id: 0.02, elements: 2}
    - {length: 0.5, od: 0.1, elements: 2}
magnetic_bearings:
  AMB1: {type: radial, at: 0.25, stiffness: 1e7}
backup_bearings:
  BB1: {at: 0.0, clearance: 0.2e-3, journal_radius: 0.05, contact: {stiffness: 1e8},
        friction: 0.1}
axial_backup_bearings:
  ABB: {at: 0.0, radius: 0.05, airgap: 0.3e-3, stiffness: 1e8, friction: 0.1}
drop: {time: 0.01, fail: [AMB1]}
simulation: {duration: 0.1, sample_rate: 10000}
metrics: {window: 0.01, bearings: [BB1]}
)";

ProblemSpec Problem() { return LoadProblemFromString(kProblem, "p.yaml"); }

/// The message of ValidateProblem after the location (from the key path on).
std::string ValidateText(const ProblemSpec& p, const std::string& path) {
  try {
    ValidateProblem(p);
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::size_t at = m.find(path + ": ");
    return at == std::string::npos ? m : m.substr(at);
  }
  return "valid";
}

/// The loader's message for the same change given as --set, after the location.
std::string LoadText(const std::string& path, const std::string& value) {
  try {
    LoadProblemFromString(kProblem, "p.yaml", {{path, value}});
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::size_t at = m.find(path + ": ");
    return at == std::string::npos ? m : m.substr(at);
  }
  return "valid";
}

TEST(ProblemValidator, LoadedProblemIsValid) { EXPECT_NO_THROW(ValidateProblem(Problem())); }

TEST(ProblemValidator, SetThenValidateGivesTheLoadersMessage) {
  struct Case {
    const char* path;
    double value;
    const char* text;
  };
  for (const Case& c :
       {Case{"rotor.shaft[0].id", 0.1, "0.1"}, Case{"drop.time", 0.1, "0.1"},
        Case{"backup_bearings.BB1.at", 1.5, "1.5"}, Case{"axial_backup_bearings.ABB.pads", 2, "2"},
        Case{"metrics.window", 1e-5, "1e-5"}}) {
    SCOPED_TRACE(c.path);
    ProblemSpec p = Problem();
    SetNumber(&p, c.path, c.value);
    const std::string validated = ValidateText(p, c.path);
    EXPECT_NE(validated, "valid");
    EXPECT_EQ(validated, LoadText(c.path, c.text));
  }
}

TEST(ProblemValidator, CrossKeyChecksOnAHandMadeSpec) {
  ProblemSpec p = Problem();
  p.drop.fail = {"AMB9"};
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "drop.fail[0]",
                       "the name of a magnetic bearing (AMB1)", "'AMB9'", "did you mean 'AMB1'?");
  p = Problem();
  p.metrics.bearings = {"BB1", "BB1"};
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "metrics.bearings[1]", "each name once");
  p = Problem();
  p.axial_backup_bearings[0].name = "BB1";
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "axial_backup_bearings.BB1",
                       "a component name not used by another component",
                       "already used by backup_bearings.BB1");
  p = Problem();
  p.backup_bearings[0].name = "BB 1";
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "a component name of letters");
  p = Problem();
  p.rotor.shaft.clear();
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "rotor.shaft", "at least one shaft section");
  p = Problem();
  p.loads.axial_force_table = {{0, 1}, {0, 2}};
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "loads.axial_force.table[1][0]",
                       "a time after the previous row's 0 s");
  p = Problem();
  p.simulation.rtol = std::nan("");
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "simulation.rtol",
                       "expected a finite number, found nan");
  p = Problem();
  p.rotor.shaft[0].elements = 0;
  TD_EXPECT_THROW_WITH(ValidateProblem(p), InputError, "rotor.shaft[0].elements",
                       "expected an integer >= 1, found 0");
}

TEST(ProblemValidator, ComponentErrorsNameTheComponentsLine) {
  ProblemSpec p = Problem();
  p.backup_bearings[0].clearance = -1;
  TD_EXPECT_THROW_WITH(
      ValidateProblem(p), InputError,
      "p.yaml:8:3: backup_bearings.BB1.clearance: expected a number > 0, found -1");
}

}  // namespace
}  // namespace touchdown::sim
