#pragma once
// The attributes of one key of the problem format (private to the sim library): unit, documented
// range, physical limit, plausible range, required/optional, one-line doc and the text of the
// docs table. A Describe() function (describe.h) gives one Key per field; every archive (the
// catalog behind get/set by path, the validator, the writer, the docs tables) reads it.
#include <string>
#include <utility>

#include "touchdown/sim/yaml_reader.h"  // Bounds

namespace touchdown::sim::format {

/// A closed range of values with the reason for it (a physical limit or a plausible range).
struct Range {
  double lo = -1e20, hi = 1e20;
  std::string why =
      "no parameter of a rotor model comes near 1e20 in SI units; such values overflow the "
      "model's arithmetic";
  bool Contains(double v) const { return v >= lo && v <= hi; }
  bool IsDefaultLimit() const;
};

/// Description of one key (or of a section / component map: then only the doc texts matter).
struct Key {
  std::string units;  ///< "N/m", "-" (dimensionless), "" for names, flags and choices
  std::string doc;    ///< one line (FieldInfo::doc); also the docs table's meaning unless `meaning`
  Bounds bounds;      ///< documented range of a number or integer (the loader's "expected")
  bool required = false;
  std::string what;  ///< required key: said in the "missing key" message ("" = nothing)
  /// Physical limit (an error outside): no engineering problem has values beyond it.
  Range limit;
  /// Plausible engineering range (a warning outside); empty `why` = no plausibility check.
  Range plausible{-1e300, 1e300, ""};
  bool structural = false;    ///< a change rebuilds the rotor (rotor.*, every `at`)
  bool all_required = false;  ///< a section whose keys are all required (rotor.material)
  std::string non_empty;      ///< a required sequence: the loader's "expected" when it is empty
  // Docs table only.
  std::string meaning;       ///< longer text of the docs table ("" = doc)
  std::string type_text;     ///< type column ("" = from the type and bounds)
  std::string default_text;  ///< default column ("" = the default value)
  std::string units_text;    ///< unit column when it is not `units` ("× clearance")

  Key& Required(std::string what_text = "") {
    required = true;
    what = std::move(what_text);
    return *this;
  }
  Key& Limit(double lo, double hi, std::string why) {
    limit = {lo, hi, std::move(why)};
    return *this;
  }
  Key& Plausible(double lo, double hi, std::string why) {
    plausible = {lo, hi, std::move(why)};
    return *this;
  }
  Key& Structural() {
    structural = true;
    return *this;
  }
  Key& NonEmpty(std::string expected) {
    non_empty = std::move(expected);
    return *this;
  }
  Key& AllRequired() {
    all_required = true;
    return *this;
  }
  Key& Meaning(std::string text) {
    meaning = std::move(text);
    return *this;
  }
  Key& Type(std::string text) {
    type_text = std::move(text);
    return *this;
  }
  Key& Default(std::string text) {
    default_text = std::move(text);
    return *this;
  }
  Key& UnitText(std::string text) {
    units_text = std::move(text);
    return *this;
  }
};

/// A number or integer key: unit, documented range, one-line doc.
inline Key K(std::string units, const Bounds& bounds, std::string doc) {
  Key k;
  k.units = std::move(units);
  k.bounds = bounds;
  k.doc = std::move(doc);
  return k;
}
/// A flag, choice, name or section: doc only.
inline Key K(std::string doc) {
  Key k;
  k.doc = std::move(doc);
  return k;
}

/// Why the keys of a conditional block (When) are not in use: the note get/set by path gives
/// ("only with a housing: {mass, stiffness, damping}") and, for a file that gives such a key
/// anyway, the loader's expected / found / hint ("{key}" in `expected` is the key's name).
struct Inactive {
  std::string note;
  std::string expected;
  std::string found;
  std::string hint;
  bool at_key = false;  ///< the loader's message points at the key text, not at its value
};

}  // namespace touchdown::sim::format
