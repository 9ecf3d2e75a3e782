// Fuzz target: the study loader of `sweep`, `sensitivity` and `optimize` (touchdown::optimize).
// The input is a study file (YAML text) read for each of the three commands, then, when its
// `problem` is one of the shipped problems/*.yaml, checked against that problem (CheckStudy:
// variable, sweep and draw paths, metric names), as the commands do before simulating. Nothing
// is simulated. Relative paths resolve against problems/ (TOUCHDOWN_FUZZ_PROBLEMS_DIR).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "touchdown/optimize/evaluator.h"
#include "touchdown/optimize/study.h"
#include "touchdown/sim/error.h"

namespace {

namespace fs = std::filesystem;
namespace opt = touchdown::optimize;

// One evaluator per shipped problem (loading and assembling a rotor costs milliseconds; the
// fuzzer's inputs name the same few files again and again). Null for any other path: the fuzzer
// must not make the loader read arbitrary files (devices, /proc) through `problem:`.
const opt::Evaluator* ShippedEvaluator(const std::string& problem) {
  static std::map<std::string, std::shared_ptr<const opt::Evaluator>> cache;
  std::error_code ec;
  const fs::path dir = fs::canonical(TOUCHDOWN_FUZZ_PROBLEMS_DIR, ec);
  const fs::path p = fs::weakly_canonical(problem, ec);
  if (ec || p.parent_path() != dir || p.extension() != ".yaml" || !fs::is_regular_file(p, ec))
    return nullptr;
  auto it = cache.find(p.string());
  if (it == cache.end()) {
    std::shared_ptr<const opt::Evaluator> e;
    try {
      e = opt::MakeSimulatorEvaluator(p.string());
    } catch (const touchdown::sim::InputError&) {  // a study file named as the problem
    }
    it = cache.emplace(p.string(), e).first;
  }
  return it->second.get();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (opt::StudyKind kind :
       {opt::StudyKind::kSweep, opt::StudyKind::kSensitivity, opt::StudyKind::kOptimize}) {
    try {
      const opt::StudySpec study =
          opt::LoadStudyFromString(text, "<fuzz>", kind, TOUCHDOWN_FUZZ_PROBLEMS_DIR);
      if (const opt::Evaluator* e = ShippedEvaluator(study.problem)) opt::CheckStudy(study, *e);
    } catch (const touchdown::sim::InputError&) {
    }
  }
  return 0;
}
