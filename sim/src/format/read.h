#pragma once
// The reading archive (private to the sim library): YAML -> ProblemSpec by the description
// (format/describe.h), on the strict YamlReader. Every map first declares the keys its
// description lists and rejects the others (so a typo is reported as "unknown key, did you
// mean" before any "missing key"), then reads typed, checked values in the description's
// order. Errors are collected per top-level key, per rotor key and per component or shaft
// section, so one run reports them all.
#include <string>
#include <vector>

#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim::format {

/// Input errors collected where reading can go on (another component, another section).
class ErrorList {
 public:
  /// Runs `read`; an InputError is recorded and false returned.
  template <class F>
  bool Try(F&& read) {
    try {
      read();
      return true;
    } catch (const InputError& e) {
      Record(e.what());
      return false;
    }
  }
  void Add(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  /// Throws the one error, or all of them in one InputError (one per line, first first).
  void ThrowIfAny() const;

 private:
  /// A message may already list several errors (all unknown keys of a map): one per line, the
  /// count line dropped (it is recounted).
  void Record(const std::string& text);
  std::vector<std::string> messages_;
};

/// The keys of the top level of a problem file (rotor, supports, ...), in file order.
std::vector<std::string> ProblemKeys();

/// Reads every key of the problem map `root` (whose own unknown keys the caller has checked)
/// into `spec` (source_file set), collecting errors in `errors`.
void ReadProblemKeys(const YamlMap& root, ProblemSpec* spec, ErrorList* errors);

}  // namespace touchdown::sim::format
