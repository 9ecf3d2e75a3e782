// Fuzz target: the problem loader on arbitrary YAML text. Bad input must be an InputError (exit
// status 2 in the CLI); anything else escaping, a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "touchdown/sim/error.h"
#include "touchdown/sim/problem_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)touchdown::sim::LoadProblemFromString(text, "<fuzz>");
  } catch (const touchdown::sim::InputError&) {
  }
  return 0;
}
