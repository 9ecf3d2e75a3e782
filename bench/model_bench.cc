// Model assembly and modal analysis of problems/turbo_2400kg.yaml (118 nodes, 2.4 t).
//   BM_AssembleTurbo          LoadProblem + AssembleModel (FE matrices, free-free modes, reduction)
//   BM_ModalAnalyzerTurbo/B   ModalAnalyzer construction + At(6000 rpm); B = basis modes, 0 = full
//   BM_CriticalSpeedsTurbo    CriticalSpeeds as `touchdown modes` does it (grid 41, 7500 rpm, basis
//   80)
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "touchdown/sim/modal_analysis.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"

namespace {

namespace sim = touchdown::sim;

const std::string kTurbo = std::string(TOUCHDOWN_SOURCE_DIR) + "/problems/turbo_2400kg.yaml";

const sim::Model& TurboModel() {
  static const std::shared_ptr<const sim::Model> model =
      sim::AssembleModel(sim::LoadProblem(kTurbo));
  return *model;
}

void BM_AssembleTurbo(benchmark::State& state) {
  int nodes = 0;
  for (auto _ : state) {
    auto model = sim::AssembleModel(sim::LoadProblem(kTurbo));
    nodes = model->n_nodes;
    benchmark::DoNotOptimize(model);
  }
  state.counters["nodes"] = nodes;
  state.counters["reduced_dofs"] = TurboModel().reduced_dofs;
}
BENCHMARK(BM_AssembleTurbo)->Unit(benchmark::kMillisecond);

// Construction (speed-independent projection) + one speed, as ComputeModes does.
void BM_ModalAnalyzerTurbo(benchmark::State& state) {
  const sim::Model& model = TurboModel();
  sim::ModalOptions mo;
  mo.max_modes = 8;  // the CLI default (--count 8)
  mo.basis_modes = static_cast<int>(state.range(0));
  std::size_t modes = 0;
  for (auto _ : state) {
    sim::ModalAnalyzer analyzer(model, mo);
    auto m = analyzer.At(6000.0);
    modes = m.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["modes"] = static_cast<double>(modes);
}
BENCHMARK(BM_ModalAnalyzerTurbo)->Arg(80)->Arg(0)->ArgName("basis")->Unit(benchmark::kMillisecond);

// Only At() on a prebuilt analyzer: the per-speed cost inside a Campbell/critical-speed scan.
void BM_ModalAtTurbo(benchmark::State& state) {
  const sim::Model& model = TurboModel();
  sim::ModalOptions mo;
  mo.max_modes = 8;
  mo.basis_modes = static_cast<int>(state.range(0));
  const sim::ModalAnalyzer analyzer(model, mo);
  for (auto _ : state) {
    auto m = analyzer.At(6000.0);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_ModalAtTurbo)->Arg(80)->Arg(0)->ArgName("basis")->Unit(benchmark::kMillisecond);

void BM_CriticalSpeedsTurbo(benchmark::State& state) {
  const sim::Model& model = TurboModel();
  sim::ModalOptions mo;
  mo.max_modes = 8;
  mo.basis_modes = 80;
  std::size_t found = 0;
  for (auto _ : state) {
    auto crit = sim::CriticalSpeeds(model, 7500.0, 41, mo);
    found = crit.size();
    benchmark::DoNotOptimize(crit);
  }
  state.counters["critical_speeds"] = static_cast<double>(found);
}
BENCHMARK(BM_CriticalSpeedsTurbo)->Unit(benchmark::kMillisecond);

}  // namespace
