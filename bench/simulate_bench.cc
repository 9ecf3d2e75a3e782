// Rotor-drop simulation cost (docs/performance.md). Run pinned: taskset -c 1 touchdown_bench.
//   BM_TurboDrop/rtol_exp:E   the full problems/turbo_2400kg.yaml run (1 s, drop at 0.05 s from
//                             6000 rpm into BB1, BB2 and the ABB) with simulation.rtol = 1e-E and
//                             simulation.atol = 1e-(E+3); E = 7 is the file's own setting. No files
//                             are written (output_dir ""), the metrics are still computed online.
//   BM_TurboDropUniformRate/rtol_exp:E  the same with simulation.rate_tolerance = uniform (atol in
//                             m/s on every rate).
//   BM_TurboDropNoStaticCorrection  the same at the file tolerances without the static-correction
//                             shapes.
//   BM_TurboPhase/duration_us:D     the same run cut at D us: step budget by phase.
//   BM_ContactEvents/stiff:S/events:E  the 1 s drop of turbo_2400kg.yaml (S = 0) or
//                             turbo_2400kg_stiff.yaml (S = 1) with simulation.contact_events
//                             off / on (E = 0 / 1); counters rejected, contact_starts,
//                             rejected_at_starts from one more, tracked run.
//   BM_MeshAssemble/scale_pct:P  LoadProblem + AssembleModel with every shaft section's
//                             `elements` scaled by P/100 (rotor.shaft[i].elements overrides):
//                             P = 25, 100, 425 -> 29, 118, 497 nodes; reduction stays modes: 20.
//   BM_MeshDrop/scale_pct:P   the same models, a 0.1 s run (drop at 0.05 s, first contact at
//                             ~0.059 s): cost per accepted step should not depend on the node
//                             count.
// Counters: steps (accepted); rejected (trial steps the error control rejected); vval_max (1/s, the
// run's severity: what a looser rtol costs in accuracy); sim_per_wall / sim_per_cpu (simulated s
// per wall / thread-CPU s, > 1 = faster than real time); us_per_step / cpu_us_per_step (wall /
// thread CPU per accepted step); nodes; reduced_dofs; plane_split (1 if the basis is split into the
// bending planes); basis_max_hz (highest frequency in the reduced basis).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"

namespace {

namespace sim = touchdown::sim;

const std::string kTurbo = std::string(TOUCHDOWN_SOURCE_DIR) + "/problems/turbo_2400kg.yaml";

// rotor.shaft[i].elements = round(elements_i * scale_pct / 100), at least 1, read from the file.
std::vector<touchdown::Override> MeshOverrides(int scale_pct) {
  const sim::ProblemSpec spec = sim::LoadProblem(kTurbo);
  std::vector<touchdown::Override> o;
  for (std::size_t i = 0; i < spec.rotor.shaft.size(); ++i) {
    const double scaled = spec.rotor.shaft[i].elements * scale_pct / 100.0;
    const int e = std::max(1, static_cast<int>(std::floor(scaled + 0.5)));
    o.push_back({"rotor.shaft[" + std::to_string(i) + "].elements", std::to_string(e)});
  }
  return o;
}

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void RunDrop(benchmark::State& state, const sim::Model& model) {
  long steps = 0, rejected = 0;
  double wall = 0, cpu = 0, simulated = 0;
  double vval_max = 0;
  bool ok = true;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    const sim::SimulationSummary s = sim::Simulate(model, sim::SimulateOptions{});
    cpu += ThreadCpuSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps += s.steps;
    rejected += s.integration.rejected_steps;
    simulated += s.end_time;
    ok = ok && s.IsSuccess();
    vval_max = s.vval_max;
    // The const overload: DoNotOptimize(double&) in libbenchmark 1.7 ("+m,r") can corrupt a
    // double under GCC (google/benchmark#903); this bench saw garbage vval_max values from it.
    benchmark::DoNotOptimize(s.vval_max);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(steps) / n;
  state.counters["rejected"] = static_cast<double>(rejected) / n;  // trial steps rejected
  state.counters["sim_per_wall"] = simulated / wall;
  state.counters["us_per_step"] = 1e6 * wall / static_cast<double>(steps);
  // Under load (2 cores shared with builds) thread CPU time is the steadier figure.
  state.counters["sim_per_cpu"] = simulated / cpu;
  state.counters["cpu_us_per_step"] = 1e6 * cpu / static_cast<double>(steps);
  state.counters["vval_max"] = vval_max;  // result check: does a looser rtol change the answer?
  state.counters["basis_max_hz"] = model.reduced.max_frequency_hz;
  state.counters["nodes"] = model.n_nodes;
  state.counters["reduced_dofs"] = model.reduced_dofs;
  state.counters["plane_split"] = model.reduced.plane_a > 0 ? 1 : 0;
  if (!ok) state.SkipWithError("simulation failed");
}

void BM_TurboDrop(benchmark::State& state) {
  const int e = static_cast<int>(state.range(0));
  const std::vector<touchdown::Override> o = {{"simulation.rtol", "1e-" + std::to_string(e)},
                                              {"simulation.atol", "1e-" + std::to_string(e + 3)}};
  const auto model = sim::AssembleModel(sim::LoadProblem(kTurbo, o));
  RunDrop(state, *model);
}
BENCHMARK(BM_TurboDrop)
    ->ArgName("rtol_exp")
    ->Arg(7)
    ->Arg(6)
    ->Arg(8)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_TurboDropUniformRate(benchmark::State& state) {
  const int e = static_cast<int>(state.range(0));
  const std::vector<touchdown::Override> o = {{"simulation.rtol", "1e-" + std::to_string(e)},
                                              {"simulation.atol", "1e-" + std::to_string(e + 3)},
                                              {"simulation.rate_tolerance", "uniform"}};
  const auto model = sim::AssembleModel(sim::LoadProblem(kTurbo, o));
  RunDrop(state, *model);
}
BENCHMARK(BM_TurboDropUniformRate)
    ->ArgName("rtol_exp")
    ->Arg(6)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// The same 1 s drop (file tolerances) without the static-correction shapes (rotor.reduction =
// {modes: 20, static_correction: false}: 4 rigid + 20 flexible = 24 coordinates). Less accurate
// at the contact ports; shows how much of the step count the high Ritz frequencies cost.
void BM_TurboDropNoStaticCorrection(benchmark::State& state) {
  const auto model = sim::AssembleModel(
      sim::LoadProblem(kTurbo, {{"rotor.reduction", "{modes: 20, static_correction: false}"}}));
  RunDrop(state, *model);
}
BENCHMARK(BM_TurboDropNoStaticCorrection)->Iterations(1)->Unit(benchmark::kSecond);

// Step budget by phase (drop at 0.05 s; the loader wants the drop before the end of the run):
// simulation.duration = 0.0501 s is the levitated phase on the AMBs plus 0.1 ms after the drop,
// 0.1 s adds the fall and the first ~43 ms of contact, 0.3 s a longer stretch of contact.
void BM_TurboPhase(benchmark::State& state) {
  const double duration = 1e-6 * static_cast<double>(state.range(0));
  const auto model = sim::AssembleModel(
      sim::LoadProblem(kTurbo, {{"simulation.duration", std::to_string(duration)}}));
  RunDrop(state, *model);
}
BENCHMARK(BM_TurboPhase)
    ->ArgName("duration_us")
    ->Arg(50100)
    ->Arg(100000)
    ->Arg(300000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// simulation.contact_events off / on (docs/performance.md, "Contact events") on the 1 s turbo drop
// at the file tolerances, stiff:0 = problems/turbo_2400kg.yaml, stiff:1 =
// problems/turbo_2400kg_stiff.yaml. Timed runs as RunDrop; then one more run with
// SimulateOptions::track_contact_starts (not timed) gives the counters rejected (trial steps
// rejected by the error control), contact_starts and rejected_at_starts (rejections of the step
// a contact start fell in and of the next one).
void BM_ContactEvents(benchmark::State& state) {
  const bool stiff = state.range(0) != 0, events = state.range(1) != 0;
  const std::string file = std::string(TOUCHDOWN_SOURCE_DIR) + "/problems/" +
                           (stiff ? "turbo_2400kg_stiff.yaml" : "turbo_2400kg.yaml");
  const auto model = sim::AssembleModel(
      sim::LoadProblem(file, {{"simulation.contact_events", events ? "true" : "false"}}));
  RunDrop(state, *model);
  sim::SimulateOptions tracked;
  tracked.track_contact_starts = true;
  const sim::SimulationSummary s = sim::Simulate(*model, tracked);
  state.counters["rejected"] = static_cast<double>(s.integration.rejected_steps);
  state.counters["contact_starts"] = static_cast<double>(s.integration.contact_starts);
  state.counters["rejected_at_starts"] =
      static_cast<double>(s.integration.rejected_at_contact_starts);
}
BENCHMARK(BM_ContactEvents)
    ->ArgNames({"stiff", "events"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_MeshAssemble(benchmark::State& state) {
  const std::vector<touchdown::Override> o = MeshOverrides(static_cast<int>(state.range(0)));
  int nodes = 0, reduced = 0;
  for (auto _ : state) {
    const auto model = sim::AssembleModel(sim::LoadProblem(kTurbo, o));
    nodes = model->n_nodes;
    reduced = model->reduced_dofs;
    benchmark::DoNotOptimize(model);
  }
  state.counters["nodes"] = nodes;
  state.counters["reduced_dofs"] = reduced;
}
BENCHMARK(BM_MeshAssemble)
    ->ArgName("scale_pct")
    ->Arg(25)
    ->Arg(100)
    ->Arg(425)
    ->Unit(benchmark::kMillisecond);

void BM_MeshDrop(benchmark::State& state) {
  std::vector<touchdown::Override> o = MeshOverrides(static_cast<int>(state.range(0)));
  o.push_back({"simulation.duration", "0.1"});
  const auto model = sim::AssembleModel(sim::LoadProblem(kTurbo, o));
  RunDrop(state, *model);
}
BENCHMARK(BM_MeshDrop)
    ->ArgName("scale_pct")
    ->Arg(25)
    ->Arg(100)
    ->Arg(425)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
