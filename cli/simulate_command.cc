// `touchdown simulate PROBLEM [-o DIR] [--set PATH=VALUE ...]`: one rotor drop.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "common.h"
#include "progress.h"
#include "touchdown/sim/simulator.h"
#include "touchdown/sim/timeseries_writer.h"

namespace touchdown::cli {
namespace {

// Ctrl-C / SIGTERM end the run cleanly: the simulator stops at the next step, writes the
// summary of what it has, and the command exits 1 (a failed run).
std::atomic<bool> g_interrupt{false};
extern "C" void OnSignal(int) { g_interrupt.store(true); }

struct SimulateCliOptions {
  CommonOptions common;
  std::string output_dir = "out/simulate";
};

int RunSimulate(const SimulateCliOptions& o) {
  const auto model = LoadModel(o.common);
  sim::SimulateOptions so;
  WriteJsonFile(o.output_dir, "model.json", ModelJson(*model));  // for `touchdown report`
  ProgressLine progress("simulate", o.common.quiet);
  so.progress = [&progress](double t, double t_end) { progress.Update(t, t_end, "s simulated"); };
  so.interrupt = &g_interrupt;
  // A signal the caller ignores stays ignored (e.g. SIGINT in a background job of a script).
  using Handler = void (*)(int);
  auto install = [](int sig) {
    const Handler previous = std::signal(sig, OnSignal);
    if (previous == SIG_IGN) std::signal(sig, SIG_IGN);
    return previous;
  };
  const Handler old_int = install(SIGINT), old_term = install(SIGTERM);
  sim::CsvSampleSink csv(o.output_dir);  // DIR/timeseries.csv
  const sim::SimulationSummary s = sim::Simulate(*model, so, &csv);
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  progress.Done();
  WriteTextFile(o.output_dir, "summary.json", s.ToJson() + "\n");
  std::fputs(s.BriefReport().c_str(), stdout);
  std::printf("  wrote %s/timeseries.csv, %s/summary.json and %s/model.json\n",
              o.output_dir.c_str(), o.output_dir.c_str(), o.output_dir.c_str());
  return s.IsSuccess() ? 0 : 1;
}

}  // namespace

void RegisterSimulate(CLI::App& app) {
  auto* o = new SimulateCliOptions;
  CLI::App* cmd = app.add_subcommand("simulate", "simulate one rotor delevitation event");
  AddCommonOptions(cmd, &o->common, "problem file (YAML)");
  cmd->add_option("-o,--output", o->output_dir, "output directory")->capture_default_str();
  cmd->add_flag("-q,--quiet", o->common.quiet, "no progress line");
  cmd->callback([o] { RunCommand([o] { return RunSimulate(*o); }); });
}

}  // namespace touchdown::cli
