// Strict YAML problem loader: problems/*.yaml (docs/problem-format.md) -> ProblemSpec.
// The keys are read by the reading archive (format/read.h) from the one description of the
// format (format/describe.h); here: the file-level checks, drop.time inside the run, and the
// spec-level checks of ValidateProblem located in the file.
#include "touchdown/sim/problem_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "format/problem_validator.h"
#include "format/read.h"
#include "touchdown/core/message_text.h"
#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim {

namespace {

/// drop.time must fall inside the simulated interval.
void CheckDropInsideRun(const YamlMap& root, const DropSpec& drop, const SimulationSpec& sim) {
  if (drop.time < sim.duration) return;
  const std::string expected = "drop.time (" + FormatNumber(drop.time) +
                               " s) before the end of the run (simulation.duration " +
                               FormatNumber(sim.duration) + " s)";
  if (auto d = root.Find("drop"); d && d->IsMap() && d->AsMap().Has("time"))
    d->AsMap().Get("time").Fail(expected, FormatNumber(drop.time));
  if (auto s = root.Find("simulation"); s && s->IsMap() && s->AsMap().Has("duration"))
    s->AsMap().Get("duration").Fail(expected, FormatNumber(sim.duration));
  throw InputError(root.where(), "drop.time", expected, FormatNumber(drop.time));
}

/// Where the value at key path `path` ("rotor.shaft[1].id") is in the document: the deepest
/// node of the path that is present (a default value is reported at its parent map), or
/// `fallback` when not even the first key is.
SourceLocation LocateInDocument(const YamlDocument& doc, const std::string& path,
                                const SourceLocation& fallback) {
  YAML::Node node = doc.tree();
  YAML::Mark mark = YAML::Mark::null_mark();
  std::string walked;
  std::size_t pos = 0;
  while (pos < path.size()) {
    std::string key;
    bool index = false;
    if (path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      if (close == std::string::npos) break;
      key = path.substr(pos + 1, close - pos - 1);
      index = true;
      pos = close + 1;
    } else {
      if (path[pos] == '.') ++pos;
      const std::size_t end = path.find_first_of(".[", pos);
      key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      pos = end == std::string::npos ? path.size() : end;
    }
    YAML::Node next;
    if (index && node.IsSequence()) {
      const std::size_t i = std::stoul(key);  // digits written by the validator
      if (i >= node.size()) break;
      const YAML::Node& seq = node;
      next.reset(seq[i]);
    } else if (!index && node.IsMap()) {
      bool found = false;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == key) {
          next.reset(it->second);
          // An empty value has no useful mark: use its key's.
          mark = it->second.IsNull() ? it->first.Mark() : it->second.Mark();
          found = true;
          break;
        }
      }
      if (!found) break;
    } else {
      break;
    }
    if (index) mark = next.Mark();
    walked = index ? walked + "[" + key + "]" : JoinKeyPath(walked, key);
    node.reset(next);
  }
  if (walked.empty()) return fallback;
  return doc.Root().source()->Locate(walked, mark);
}

ProblemSpec ReadProblem(const YamlDocument& doc, const std::string& source_file,
                        std::vector<std::string>* warnings) {
  const YamlValue root_value = doc.Root();
  if (!root_value.IsMap()) root_value.Fail("a map of problem keys (rotor, supports, ...)");
  const YamlMap root = root_value.AsMap();
  // A study or identification file where a problem is expected (they name their problem under
  // `problem:`): say what the file is instead of listing its keys as unknown.
  if (!root.Has("rotor") && root.Has("problem")) {  // rotor first: Has() marks a key known
    for (const YamlMap::Entry& e : root.Entries()) {
      if (e.key != "problem") continue;
      throw InputError(e.key_where, "problem",
                       "a problem file (top-level keys rotor, supports, ...)",
                       "a study or identification file (it names its problem under 'problem:')",
                       "run it with touchdown sweep, sensitivity, optimize or identify; info, "
                       "modes and simulate take the problem file it names");
    }
  }
  root.Allow(format::ProblemKeys());
  // Every error where reading can go on: unknown keys, then each section and component.
  format::ErrorList errors;
  errors.Try([&] { root.CheckNoUnknownKeys(); });
  ProblemSpec p;
  p.source_file = source_file;
  format::ReadProblemKeys(root, &p, &errors);
  errors.ThrowIfAny();
  CheckDropInsideRun(root, p.drop, p.simulation);
  // The spec-level checks (the same ones ValidateProblem runs), located in the file; warnings
  // go to `warnings`, each with its location.
  for (ProblemFinding f : CheckProblem(p)) {
    f.where = LocateInDocument(doc, f.path, f.where);
    if (f.warning) {
      warnings->push_back(f.where.ToString() + ": warning: " + f.hint);
    } else {
      errors.Add(f.ToError().what());
    }
  }
  errors.ThrowIfAny();
  return p;
}

ProblemSpec LoadDocument(YamlDocument doc, const std::vector<Override>& overrides,
                         const std::string& source_file,
                         std::vector<std::string>* warnings = nullptr) {
  // An override may create a section the schema knows (`simulation.duration` on a file
  // without `simulation:`), never a component.
  for (const auto& o : overrides) doc.ApplyOverride(o, ProblemSectionKeys);
  std::vector<std::string> ignored;
  return ReadProblem(doc, source_file, warnings ? warnings : &ignored);
}

}  // namespace

ProblemSpec LoadProblem(const std::string& path, const std::vector<Override>& overrides) {
  return LoadDocument(YamlDocument::FromFile(path), overrides, path);
}

ProblemSpec LoadProblemFromString(const std::string& yaml, const std::string& file_label,
                                  const std::vector<Override>& overrides) {
  return LoadDocument(YamlDocument::FromString(yaml, file_label), overrides, "");
}

LoadResult LoadProblemWithWarnings(const std::string& path,
                                   const std::vector<Override>& overrides) {
  LoadResult r;
  r.spec = LoadDocument(YamlDocument::FromFile(path), overrides, path, &r.warnings);
  return r;
}

LoadResult LoadProblemFromStringWithWarnings(const std::string& yaml, const std::string& file_label,
                                             const std::vector<Override>& overrides) {
  LoadResult r;
  r.spec = LoadDocument(YamlDocument::FromString(yaml, file_label), overrides, "", &r.warnings);
  return r;
}

}  // namespace touchdown::sim
