#pragma once
// The one place where touchdown::identify calls the simulator: problem values by path, channel
// names, and a run sampled at chosen times. Private to identify/src.
#include <memory>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"

namespace touchdown::identify::internal {

/// The channels a run of `spec` samples, in the simulator's order (sim::ChannelNames).
std::vector<std::string> ChannelNames(const sim::ProblemSpec& spec);

/// A problem of one drop test: the problem file with `overrides` (the drop's, then the
/// parameters') applied. Throws InputError for a bad path or value.
sim::ProblemSpec LoadDropProblem(const std::string& problem_file,
                                 const std::vector<touchdown::Override>& overrides);

/// The problem file with the drop's overrides, then the values at `paths` set to `values` (same
/// sizes).
sim::ProblemSpec WithValues(const std::string& problem_file,
                            const std::vector<touchdown::Override>& drop_overrides,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values);

/// The same from the drop's problem already loaded (`base` = LoadDropProblem(problem_file,
/// drop_overrides)): a copy with sim::SetNumber at each path, validated like a loaded file, no
/// file read or YAML parse; a path the schema cannot set in place (a key absent from the
/// problem) or a structural one (rotor.*, `at`) falls back to WithValues above.
sim::ProblemSpec WithValues(const sim::ProblemSpec& base, const std::string& problem_file,
                            const std::vector<touchdown::Override>& drop_overrides,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values);

/// One simulated run sampled at chosen times.
struct SampledRun {
  sim::SimulationSummary summary;
  std::vector<double> time;                  ///< the sampled times reached (<= requested)
  std::vector<std::vector<double>> columns;  ///< columns[c][i] for each requested channel
};

/// Simulates `spec` and returns every channel at every output sample.
SampledRun SimulateAll(const sim::ProblemSpec& spec, std::vector<std::string>* channels);

/// Simulates `spec` and samples `channels` at `times` (ascending, on or off the output grid).
/// A failed run is returned with its status (and the samples it reached).
SampledRun SimulateAt(const sim::ProblemSpec& spec, const std::vector<double>& times,
                      const std::vector<std::string>& channels);

}  // namespace touchdown::identify::internal
