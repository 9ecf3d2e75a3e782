// Fuzz target: `--set PATH=VALUE` parsing and application. Each input line is one --set text,
// applied to the turbo demo problem (problems/turbo_2400kg.yaml, embedded at build time as
// TOUCHDOWN_FUZZ_BASE_PROBLEM's path and read once).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "touchdown/core/error.h"
#include "touchdown/sim/problem_loader.h"

namespace {
const std::string& BaseProblem() {
  static const std::string text = [] {
    std::ifstream in(TOUCHDOWN_FUZZ_BASE_PROBLEM);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<touchdown::Override> overrides;
  std::istringstream lines(text);
  std::string line;
  try {
    while (std::getline(lines, line) && overrides.size() < 8)
      overrides.push_back(touchdown::ParseOverride(line));
    (void)touchdown::sim::LoadProblemFromString(BaseProblem(), "<fuzz base>", overrides);
  } catch (const touchdown::InputError&) {
  }
  return 0;
}
