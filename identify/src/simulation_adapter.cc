#include "simulation_adapter.h"

#include <algorithm>

#include "touchdown/sim/sample_sink.h"
#include "touchdown/sim/yaml_reader.h"

namespace touchdown::identify::internal {

std::vector<std::string> ChannelNames(const sim::ProblemSpec& spec) {
  return sim::ChannelNames(*sim::AssembleModel(spec));
}

sim::ProblemSpec LoadDropProblem(const std::string& problem_file,
                                 const std::vector<sim::Override>& overrides) {
  return sim::LoadProblem(problem_file, overrides);
}

sim::ProblemSpec WithValues(const std::string& problem_file,
                            const std::vector<sim::Override>& drop_overrides,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values) {
  TD_CHECK(paths.size() == values.size(), "one value per path");
  std::vector<sim::Override> o = drop_overrides;
  for (size_t i = 0; i < paths.size(); ++i) o.push_back({paths[i], sim::FormatNumber(values[i])});
  return sim::LoadProblem(problem_file, o);
}

namespace {
SampledRun Run(const sim::ProblemSpec& spec, sim::SampleRecorder* recorder) {
  SampledRun run;
  const std::shared_ptr<const sim::Model> model = sim::AssembleModel(spec);
  sim::SimulateOptions options;
  options.stop_when_rotor_stopped = false;  // the fit compares every requested sample
  run.summary = sim::Simulate(*model, options, recorder);
  run.time = recorder->time();
  for (const std::string& c : recorder->channels()) run.columns.push_back(recorder->Column(c));
  return run;
}
}  // namespace

SampledRun SimulateAll(const sim::ProblemSpec& spec, std::vector<std::string>* channels) {
  sim::SampleRecorder recorder;
  SampledRun run = Run(spec, &recorder);
  *channels = recorder.channels();
  return run;
}

SampledRun SimulateAt(const sim::ProblemSpec& spec, const std::vector<double>& times,
                      const std::vector<std::string>& channels) {
  sim::SampleRecorder recorder;
  recorder.set_times(times);
  recorder.set_channels(channels);
  SampledRun run = Run(spec, &recorder);
  if (run.columns.size() != channels.size()) run.columns.assign(channels.size(), {});
  return run;
}

}  // namespace touchdown::identify::internal
