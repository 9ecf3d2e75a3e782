// Fuzz target: the study loader of `sweep`, `sensitivity` and `optimize` (touchdown::optimize).
// The input is a study file (YAML text) read for each of the three commands, then, when its
// `problem` is one of three shipped problems, checked against that problem (CheckStudy:
// variable, sweep and draw paths, metric names), as the commands do before simulating. Nothing
// is simulated. Relative paths resolve against problems/ (TOUCHDOWN_FUZZ_PROBLEMS_DIR).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "touchdown/core/error.h"
#include "touchdown/optimize/evaluator.h"
#include "touchdown/optimize/study.h"

namespace {

namespace fs = std::filesystem;
namespace opt = touchdown::optimize;

// The problems a fuzzed study may name and be checked against (CheckStudy): the study seeds'
// problems and the smallest one. Their evaluators are built once (assembling the turbo rotor
// takes seconds under the sanitizers) in LLVMFuzzerInitialize, before the per-input timeout
// applies. Any other path: no check, so the fuzzer cannot make the loader read arbitrary files
// (devices, /proc) through `problem:`.
const char* const kCheckedProblems[] = {"turbo_2400kg.yaml", "vertical_flywheel.yaml",
                                        "two_disk.yaml"};

const opt::Evaluator* ShippedEvaluator(const std::string& problem) {
  static std::map<std::string, std::shared_ptr<const opt::Evaluator>> cache;
  std::error_code ec;
  const fs::path dir = fs::canonical(TOUCHDOWN_FUZZ_PROBLEMS_DIR, ec);
  const fs::path p = fs::weakly_canonical(problem, ec);
  if (ec || p.parent_path() != dir) return nullptr;
  bool allowed = false;
  for (const char* name : kCheckedProblems) allowed = allowed || p.filename() == name;
  if (!allowed) return nullptr;
  auto it = cache.find(p.string());
  if (it == cache.end())
    it = cache.emplace(p.string(), opt::MakeSimulatorEvaluator(p.string())).first;
  return it->second.get();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  for (const char* name : kCheckedProblems)
    (void)ShippedEvaluator(std::string(TOUCHDOWN_FUZZ_PROBLEMS_DIR) + "/" + name);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (opt::StudyKind kind :
       {opt::StudyKind::kSweep, opt::StudyKind::kSensitivity, opt::StudyKind::kOptimize}) {
    try {
      const opt::StudySpec study =
          opt::LoadStudyFromString(text, "<fuzz>", kind, TOUCHDOWN_FUZZ_PROBLEMS_DIR);
      if (const opt::Evaluator* e = ShippedEvaluator(study.problem)) opt::CheckStudy(study, *e);
    } catch (const touchdown::InputError&) {
    }
  }
  return 0;
}
