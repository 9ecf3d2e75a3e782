#pragma once
// The field registry behind problem_schema.h (private to the sim library): groups of keys
// (the root, rotor, rotor.shaft[i], components by name, loads, drop, simulation, metrics), each
// key with its description and type-erased accessors on the spec part that holds it.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "touchdown/core/yaml_reader.h"  // Bounds
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim::schema {

/// One key, relative to its group ("contact.stiffness"), with accessors on the group's object.
struct Field {
  std::string key;
  FieldInfo info;  ///< pattern filled in when the group is registered
  Bounds bounds;   ///< numbers and integers
  std::function<double(const void*)> get_number;          ///< kNumber, kInteger
  std::function<void(void*, double)> set_number;          ///< kNumber, kInteger (checked before)
  std::function<std::string(const void*)> get_text;       ///< every type
  std::function<bool(void*, std::string_view)> set_text;  ///< kBool, kChoice, kText; false: bad
  std::function<bool(const void*)> active;                ///< null: always in use
  std::string inactive_note;                              ///< "only with modal damping"
  /// Physical limit (an error outside): no engineering problem has values beyond it, and the
  /// model cannot give a meaningful answer there (overflow, no convergence). `why` says so.
  struct Range {
    double lo = -1e20, hi = 1e20;
    std::string why =
        "no parameter of a rotor model comes near 1e20 in SI units; such values overflow the "
        "model's arithmetic";
    bool Contains(double v) const { return v >= lo && v <= hi; }
  };
  Range limit;
  /// Plausible engineering range (a warning outside); empty `why` = no plausibility check.
  Range plausible{-1e300, 1e300, ""};
  bool IsActive(const void* object) const { return !active || active(object); }
};

/// A set of keys under one prefix: the root (prefix ""), a section ("simulation"), a sequence
/// ("rotor.shaft", items by index) or a component map ("backup_bearings", items by name).
struct Group {
  enum class Kind { kSingle, kIndexed, kNamed };
  std::string prefix;
  Kind kind = Kind::kSingle;
  std::vector<Field> fields;
  std::function<std::size_t(const ProblemSpec&)> count;              ///< 1 for kSingle
  std::function<void*(ProblemSpec&, std::size_t)> item;              ///< object of item i
  std::function<std::string(const ProblemSpec&, std::size_t)> name;  ///< kNamed
  std::function<SourceLocation(const ProblemSpec&, std::size_t)> where;

  /// Path of item i: "rotor", "rotor.shaft[2]", "backup_bearings.BB1".
  std::string ItemPath(const ProblemSpec& spec, std::size_t i) const;
  /// Path of a key of item i.
  std::string KeyPath(const ProblemSpec& spec, std::size_t i, const Field& f) const;
};

/// Every group, in file order.
const std::vector<Group>& Groups();

/// A key resolved in one spec.
struct Slot {
  const Group* group = nullptr;
  const Field* field = nullptr;
  std::size_t index = 0;  ///< item of the group
  std::string path;       ///< canonical path
};

/// Resolves `path` in `spec`; InputError (unknown component, unknown key with "did you mean",
/// key not in use) otherwise. `require_active`: a key of a form not in use is an error.
Slot Resolve(const ProblemSpec& spec, std::string_view path, bool require_active = true);

/// The fixed keys of the sections (maps an override may create when absent) directly under the map
/// at canonical path `parent` ("" = the top level: rotor, loads, drop, simulation, ...;
/// "backup_bearings.BB1": contact, housing, inner_race), for "did you mean" when an override names
/// a missing one.
std::vector<std::string> SectionKeys(const std::string& parent);

/// Why a value is refused: empty `expected` = valid.
struct Refusal {
  std::string expected;  ///< "a number > 0", "a finite number", "an integer >= 1", ...
  std::string hint;      ///< the physical limit's reason, when that was the check
};
/// The checks of one key's value, in the loader's words: type, documented range, then the
/// physical limit.
Refusal NumberExpectation(const Field& f, double value);

/// A warning sentence when `value` is valid but outside the key's plausible range, else "".
std::string PlausibilityWarning(const Field& f, double value, const std::string& path);

/// The range check of a number for key `f`: throws InputError at `where`/`path` with the
/// loader's expected/found text.
void CheckNumber(const Field& f, double value, const SourceLocation& where,
                 const std::string& path);

}  // namespace touchdown::sim::schema
