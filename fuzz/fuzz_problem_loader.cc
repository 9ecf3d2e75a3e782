// Fuzz target: the problem loader on arbitrary YAML text, then the writer and the checks on what
// loaded. Bad input must be an InputError (exit status 2 in the CLI); anything else escaping, a
// crash, a hang, a sanitizer report, or a loaded problem whose written YAML does not reload to
// an equal spec is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "touchdown/core/error.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace touchdown;
  using namespace touchdown::sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  ProblemSpec p;
  try {
    p = LoadProblemFromString(text, "<fuzz>");
  } catch (const InputError&) {
    return 0;
  }
  (void)ProblemWarnings(p);
  for (const auto& path : NumericPaths(p)) (void)GetNumber(p, path);
  // A loaded problem is valid: its written form must load, to the same spec.
  if (!(LoadProblemFromString(WriteProblemYaml(p), "<written>") == p)) std::abort();
  return 0;
}
