#pragma once
/// The problem schema: typed get/set by dotted path and the list of every key of a problem file
/// (path, type, range, unit, one-line doc). Like the loader, the validator, the YAML writer and
/// the "did you mean" hints, it walks the one description of the format
/// (sim/src/format/describe.h). See docs/problem-format.md.
///
/// Paths are the ones `--set` uses: map keys joined by '.', components addressed by name
/// (`backup_bearings.BB1.contact.stiffness`, `loads.unbalance.U1.phase_deg`), sequence items as
/// `rotor.shaft[2].od` or `rotor.shaft.2.od`, `loads.gravity[1]`.
///
/// Errors (unknown path, wrong type, value out of range) throw InputError naming the key path,
/// what was expected and what was found, with a "did you mean" hint where one is close.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// What a key holds.
enum class FieldType {
  kNumber,   ///< a finite double
  kInteger,  ///< an integral number (int or long member)
  kBool,     ///< true / false
  kChoice,   ///< one of a fixed set of names (an enum)
  kText,     ///< free text (the problem name)
};

/// Description of one key of the problem format.
struct FieldInfo {
  /// Path with placeholders: `<name>` for a component name, `[i]` for a sequence index,
  /// e.g. "backup_bearings.<name>.contact.stiffness", "rotor.shaft[i].od".
  std::string pattern;
  FieldType type = FieldType::kNumber;
  std::string units;  ///< "N/m", "-" (dimensionless), "" for names and flags
  std::string doc;    ///< one line
  /// Allowed range of a number or integer, as the error message states it ("a number > 0").
  double lower = 0, upper = 0;
  bool lower_open = false, upper_open = false;
  bool has_lower = false, has_upper = false;
  std::vector<std::string> choices;  ///< kChoice: allowed names, in table order
  /// true: a change alters the assembled rotor or its port nodes (rotor.*, every `at`), so the
  /// rotor (FE matrices, modes, reduced basis) must be rebuilt; false: a cheap parameter.
  bool structural = false;

  /// "a number > 0", "an integer in [1, 100000]", "true or false", "one of linear, hertz".
  std::string Expected() const;
};

/// Every key the schema knows, in file order (from the description, with placeholders).
const std::vector<FieldInfo>& ProblemFields();

/// The description of the key at `path` in `spec` (throws InputError for an unknown path).
const FieldInfo& DescribeField(const ProblemSpec& spec, std::string_view path);

/// Concrete paths of every key in use in `spec` (inactive forms left out: no `modal_ratio` when
/// the damping is Rayleigh, no `inner_race` on a sliding bearing), in file order.
std::vector<std::string> FieldPaths(const ProblemSpec& spec);
/// Those of FieldPaths that hold a number or an integer (what GetNumber/SetNumber accept).
std::vector<std::string> NumericPaths(const ProblemSpec& spec);

/// The number (or integer) at `path`. InputError for an unknown path or a non-numeric key.
double GetNumber(const ProblemSpec& spec, std::string_view path);
/// Sets the number (or integer) at `path`. The value must be finite, inside the key's range and,
/// for an integer key, integral; otherwise InputError with the same expected/found text as the
/// loader. Checks that involve several keys (id < od, drop.time < duration, ...) are left to
/// ValidateProblem.
void SetNumber(ProblemSpec* spec, std::string_view path, double value);

/// Any key as text: numbers in shortest round-trip form, flags as true/false, choices by name.
std::string GetText(const ProblemSpec& spec, std::string_view path);
/// Sets any key from text, parsed by the key's type (a number, true/false, a choice name).
void SetText(ProblemSpec* spec, std::string_view path, std::string_view value);

/// The checks of the loader that do not need the YAML text: every key's type and range, and the
/// checks across keys (positions on the rotor, id < od, drop.time < duration, component names
/// unique and well spelled, names in drop.fail and metrics.bearings defined, pads, ring model,
/// table times increasing, the metrics window at least one sample). Throws InputError for the
/// first failure, naming the key path and the component's location where it is known.
/// LoadProblem runs it on every file, so a spec changed with SetNumber and then validated gives
/// the same messages as loading a file with that value.
void ValidateProblem(const ProblemSpec& spec);

/// The keys of the sections (maps) the problem format knows directly under the map at canonical
/// key path `parent` ("" = top level: rotor, supports, ..., simulation, metrics;
/// "rotor.shaft[0]": material). An override (YamlDocument::ApplyOverride) creates a missing one.
std::vector<std::string> ProblemSectionKeys(const std::string& parent);

/// The plausibility warnings of `spec` (what LoadProblem puts in ProblemSpec::warnings): values
/// valid but far outside engineering ranges ("rotor.shaft[0].od = 400 m ... typed in mm?"),
/// a journal much larger than the shaft, a BB clearance not below the AMB air gap, an ABB
/// contact radius inside the shaft.
std::vector<std::string> ProblemWarnings(const ProblemSpec& spec);

/// A loaded problem with its plausibility warnings, each "file:line:col: warning: <sentence>"
/// (located like the errors). The CLI prints them; a run summary should carry them.
struct LoadResult {
  ProblemSpec spec;
  std::vector<std::string> warnings;
};
/// LoadProblem (problem_loader.h) that also returns the warnings.
LoadResult LoadProblemWithWarnings(const std::string& path,
                                   const std::vector<Override>& overrides = {});
/// LoadProblemFromString that also returns the warnings.
LoadResult LoadProblemFromStringWithWarnings(const std::string& yaml,
                                             const std::string& file_label = "<string>",
                                             const std::vector<Override>& overrides = {});

/// YAML text of `spec` in the problem format: every key in use, numbers in shortest round-trip
/// form. LoadProblemFromString(WriteProblemYaml(s)) == s for every valid spec (disks given by
/// geometry are written by their mass properties, section materials only where they differ
/// from the rotor's).
std::string WriteProblemYaml(const ProblemSpec& spec);

// ---------------------------------------------------------------------------------------------
// Enum names: the one table used by the loader, the writer and the CLI.

template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The names of enum E in the order documented (first = default).
template <class E>
std::span<const EnumName<E>> EnumNames();

/// The name of `value` ("hertz"); aborts for a value outside the table (an internal error).
template <class E>
std::string_view ToName(E value);
/// The value named `name`; false when no entry has that name.
template <class E>
bool FromName(std::string_view name, E* value);
/// All names of E, e.g. for "one of ..." messages and CLI help.
template <class E>
std::vector<std::string> NameList();

}  // namespace touchdown::sim
