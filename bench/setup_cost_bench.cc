// Per-evaluation set-up cost of an optimizer or identification step on
// problems/turbo_2400kg.yaml: one parameter changes (BB1's contact stiffness), the rotor is
// unchanged.
//   BM_SetupFullRebuild/scale_pct:P  LoadProblem with the change as an override + AssembleModel
//                                    (FE, dense eigenproblem, reduction: the path before the
//                                    rotor/parameter split)
//   BM_SetupReuseRotor/scale_pct:P   copy of the spec, the change, AssembleModel(spec, rotor) on
//                                    a rotor assembled once (components and statics only)
//   BM_EvalSetupReparse/scale_pct:P  what a study or identification step did per simulation
//                                    before the typed schema: the problem text parsed again with
//                                    the settings as overrides, then AssembleModel(spec, rotor)
//   BM_EvalSetupTyped/scale_pct:P    what it does now: a copy of the loaded spec, SetText at the
//                                    path, ValidateProblem, AssembleModel(spec, rotor)
//   BM_StudyKey/scale_pct:P          the study's cache key (optimize::Evaluator::Key: the
//                                    effective spec resolved, written by WriteProblemYaml, SHA-1)
// P scales every rotor.shaft[i].elements (100 = 118 nodes, 425 = 497 nodes).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fstream>
#include <sstream>

#include "touchdown/core/yaml_reader.h"
#include "touchdown/optimize/evaluator.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"

namespace {

namespace sim = touchdown::sim;

const std::string kTurbo = std::string(TOUCHDOWN_SOURCE_DIR) + "/problems/turbo_2400kg.yaml";

std::vector<touchdown::Override> Mesh(int scale_pct) {
  const sim::ProblemSpec spec = sim::LoadProblem(kTurbo);
  std::vector<touchdown::Override> o;
  for (size_t i = 0; i < spec.rotor.shaft.size(); ++i) {
    const long e = std::max(1L, std::lround(spec.rotor.shaft[i].elements * scale_pct / 100.0));
    o.push_back(touchdown::ParseOverride("rotor.shaft[" + std::to_string(i) +
                                         "].elements=" + std::to_string(e)));
  }
  return o;
}

void BM_SetupFullRebuild(benchmark::State& state) {
  std::vector<touchdown::Override> o = Mesh(static_cast<int>(state.range(0)));
  o.push_back({});
  int i = 0;
  for (auto _ : state) {
    o.back() = touchdown::ParseOverride("backup_bearings.BB1.contact.stiffness=" +
                                        std::to_string(1e9 * (1 + 1e-3 * (++i % 100))));
    auto model = sim::AssembleModel(sim::LoadProblem(kTurbo, o));
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_SetupFullRebuild)
    ->ArgName("scale_pct")
    ->Arg(100)
    ->Arg(425)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_SetupReuseRotor(benchmark::State& state) {
  const sim::ProblemSpec base = sim::LoadProblem(kTurbo, Mesh(static_cast<int>(state.range(0))));
  const std::shared_ptr<const sim::Rotor> rotor = sim::AssembleRotor(base);
  int i = 0;
  for (auto _ : state) {
    sim::ProblemSpec spec = base;
    spec.backup_bearings[0].contact.stiffness = 1e9 * (1 + 1e-3 * (++i % 100));
    auto model = sim::AssembleModel(spec, rotor);
    if (model->structure != rotor) state.SkipWithError("rotor was rebuilt");
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_SetupReuseRotor)
    ->ArgName("scale_pct")
    ->Arg(100)
    ->Arg(425)
    ->Unit(benchmark::kMicrosecond);

std::string TurboText() {
  std::ifstream in(kTurbo);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Stiffness(int i) { return touchdown::FormatNumber(5e8 * (1 + 1e-3 * (i % 100))); }

void BM_EvalSetupReparse(benchmark::State& state) {
  const std::string text = TurboText();
  std::vector<touchdown::Override> o = Mesh(static_cast<int>(state.range(0)));
  const std::shared_ptr<const sim::Rotor> rotor =
      sim::AssembleRotor(sim::LoadProblemFromString(text, kTurbo, o));
  o.push_back({});
  int i = 0;
  for (auto _ : state) {
    o.back() = {"backup_bearings.BB1.contact.stiffness", Stiffness(++i)};
    auto model = sim::AssembleModel(sim::LoadProblemFromString(text, kTurbo, o), rotor);
    if (model->structure != rotor) state.SkipWithError("rotor was rebuilt");
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_EvalSetupReparse)
    ->ArgName("scale_pct")
    ->Arg(100)
    ->Arg(425)
    ->Unit(benchmark::kMicrosecond);

void BM_EvalSetupTyped(benchmark::State& state) {
  const sim::ProblemSpec base =
      sim::LoadProblemFromString(TurboText(), kTurbo, Mesh(static_cast<int>(state.range(0))));
  const std::shared_ptr<const sim::Rotor> rotor = sim::AssembleRotor(base);
  int i = 0;
  for (auto _ : state) {
    sim::ProblemSpec spec = base;
    sim::SetText(&spec, "backup_bearings.BB1.contact.stiffness", Stiffness(++i));
    sim::ValidateProblem(spec);
    auto model = sim::AssembleModel(spec, rotor);
    if (model->structure != rotor) state.SkipWithError("rotor was rebuilt");
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_EvalSetupTyped)
    ->ArgName("scale_pct")
    ->Arg(100)
    ->Arg(425)
    ->Unit(benchmark::kMicrosecond);

void BM_StudyKey(benchmark::State& state) {
  std::vector<touchdown::optimize::Setting> base;
  for (const touchdown::Override& o : Mesh(static_cast<int>(state.range(0))))
    base.push_back({o.path, o.value});
  const auto ev = touchdown::optimize::MakeSimulatorEvaluator(kTurbo, base);
  int i = 0;
  for (auto _ : state) {
    auto key = ev->Key({{"backup_bearings.BB1.contact.stiffness", Stiffness(++i)}});
    benchmark::DoNotOptimize(key);
  }
}
BENCHMARK(BM_StudyKey)->ArgName("scale_pct")->Arg(100)->Arg(425)->Unit(benchmark::kMicrosecond);

}  // namespace
