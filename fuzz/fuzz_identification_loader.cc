// Fuzz target: the identification-file loader of `touchdown identify` (touchdown::identify).
// The input is an identification file (YAML text); relative paths resolve against problems/
// (TOUCHDOWN_FUZZ_PROBLEMS_DIR), so `problem: vertical_flywheel.yaml` and the shipped data
// files are found. The loader loads the problem with every drop's overrides and each parameter
// at its initial value (no simulation); the measured files are not read here
// (fuzz_measured_data.cc fuzzes that reader).
#include <cstddef>
#include <cstdint>
#include <string>

#include "touchdown/core/error.h"
#include "touchdown/identify/identification_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)touchdown::identify::LoadIdentificationFromString(text, "<fuzz>",
                                                            TOUCHDOWN_FUZZ_PROBLEMS_DIR);
  } catch (const touchdown::InputError&) {
  }
  return 0;
}
