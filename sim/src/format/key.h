#pragma once
// The attributes of one key of the problem format (private to the sim library): unit, documented
// range, physical limit, plausible range, required/optional, one-line doc and the text of the
// docs table. A Describe() function (describe.h) gives one Key per field; every archive (the
// catalog behind get/set by path, the validator, the writer, the docs tables) reads it.
#include <string>
#include <string_view>
#include <utility>

#include "touchdown/core/yaml_reader.h"  // Bounds

namespace touchdown::sim::format {

/// The reason of the physical limit every number has unless its key says otherwise.
inline constexpr std::string_view kDefaultLimitWhy =
    "no parameter of a rotor model comes near 1e20 in SI units; such values overflow the "
    "model's arithmetic";

/// A closed range of values with the reason for it (a physical limit or a plausible range).
/// The texts of a Key are views of string literals: a description is walked on every read,
/// get/set and write, and builds no strings.
struct Range {
  double lo = -1e20, hi = 1e20;
  std::string_view why = kDefaultLimitWhy;
  bool Contains(double v) const { return v >= lo && v <= hi; }
  bool IsDefaultLimit() const { return why == kDefaultLimitWhy; }
};

/// Description of one key (or of a section / component map: then only the doc texts matter).
struct Key {
  std::string_view units;  ///< "N/m", "-" (dimensionless), "" for names, flags and choices
  std::string_view
      doc;        ///< one line (FieldInfo::doc); also the docs table's meaning unless `meaning`
  Bounds bounds;  ///< documented range of a number or integer (the loader's "expected")
  bool required = false;
  std::string_view what;  ///< required key: said in the "missing key" message ("" = nothing)
  /// Physical limit (an error outside): no engineering problem has values beyond it.
  Range limit;
  /// Plausible engineering range (a warning outside); empty `why` = no plausibility check.
  Range plausible{-1e300, 1e300, ""};
  bool structural = false;     ///< a change rebuilds the rotor (rotor.*, every `at`)
  bool all_required = false;   ///< a section whose keys are all required (rotor.material)
  std::string_view non_empty;  ///< a required sequence: the loader's "expected" when it is empty
  // Docs table only.
  std::string_view meaning;       ///< longer text of the docs table ("" = doc)
  std::string_view type_text;     ///< type column ("" = from the type and bounds)
  std::string_view default_text;  ///< default column ("" = the default value)
  std::string_view units_text;    ///< unit column when it is not `units` ("× clearance")

  Key& Required(std::string_view what_text = "") {
    required = true;
    what = what_text;
    return *this;
  }
  Key& Limit(double lo, double hi, std::string_view why) {
    limit = {lo, hi, why};
    return *this;
  }
  Key& Plausible(double lo, double hi, std::string_view why) {
    plausible = {lo, hi, why};
    return *this;
  }
  Key& Structural() {
    structural = true;
    return *this;
  }
  Key& NonEmpty(std::string_view expected) {
    non_empty = expected;
    return *this;
  }
  Key& AllRequired() {
    all_required = true;
    return *this;
  }
  Key& Meaning(std::string_view text) {
    meaning = text;
    return *this;
  }
  Key& Type(std::string_view text) {
    type_text = text;
    return *this;
  }
  Key& Default(std::string_view text) {
    default_text = text;
    return *this;
  }
  Key& UnitText(std::string_view text) {
    units_text = text;
    return *this;
  }
};

/// A number or integer key: unit, documented range, one-line doc.
inline Key K(std::string_view units, const Bounds& bounds, std::string_view doc) {
  Key k;
  k.units = units;
  k.bounds = bounds;
  k.doc = doc;
  return k;
}
/// A flag, choice, name or section: doc only.
inline Key K(std::string_view doc) {
  Key k;
  k.doc = doc;
  return k;
}

/// Why the keys of a conditional block (When) are not in use: the note get/set by path gives
/// ("only with a housing: {mass, stiffness, damping}") and, for a file that gives such a key
/// anyway, the loader's expected / found / hint ("{key}" in `expected` is the key's name).
struct Inactive {
  std::string_view note;
  std::string_view expected;
  std::string found;
  std::string_view hint;
  bool at_key = false;  ///< the loader's message points at the key text, not at its value
};

}  // namespace touchdown::sim::format

namespace touchdown::sim::format {

/// The loader's words for a failed Check (describe.h), made only when the check fails.
struct CheckText {
  std::string expected;
  std::string found;
  std::string hint;
};

}  // namespace touchdown::sim::format
