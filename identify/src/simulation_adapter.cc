#include "simulation_adapter.h"

#include <algorithm>
#include <mutex>

#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/problem_schema.h"
#include "touchdown/sim/sample_sink.h"

namespace touchdown::identify::internal {

std::vector<std::string> ChannelNames(const sim::ProblemSpec& spec) {
  return sim::ChannelNames(*sim::AssembleModel(spec));  // once per drop: no cache needed
}

sim::ProblemSpec LoadDropProblem(const std::string& problem_file,
                                 const std::vector<touchdown::Override>& overrides) {
  return sim::LoadProblem(problem_file, overrides);
}

sim::ProblemSpec WithValues(const std::string& problem_file,
                            const std::vector<touchdown::Override>& drop_overrides,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values) {
  TD_CHECK(paths.size() == values.size(), "one value per path");
  std::vector<touchdown::Override> o = drop_overrides;
  for (size_t i = 0; i < paths.size(); ++i)
    o.push_back({paths[i], touchdown::FormatNumber(values[i])});
  return sim::LoadProblem(problem_file, o);
}

sim::ProblemSpec WithValues(const sim::ProblemSpec& base, const std::string& problem_file,
                            const std::vector<touchdown::Override>& drop_overrides,
                            const std::vector<std::string>& paths,
                            const std::vector<double>& values) {
  TD_CHECK(paths.size() == values.size(), "one value per path");
  sim::ProblemSpec spec = base;
  try {
    for (size_t i = 0; i < paths.size(); ++i) {
      // Structural keys rebuild the rotor anyway; the loader derives values from some of them.
      if (sim::DescribeField(spec, paths[i]).structural) throw touchdown::InputError("structural");
      sim::SetNumber(&spec, paths[i], values[i]);
    }
    sim::ValidateProblem(spec);
    return spec;
  } catch (const touchdown::InputError&) {
    return WithValues(problem_file, drop_overrides, paths, values);
  }
}

namespace {
// The rotor structures built so far (FE matrices, modes, reduction): an identification changes
// bearing, load and speed values, which reuse the rotor (sim::RotorFits); the model built on a
// reused rotor is bitwise the one AssembleModel(spec) builds.
std::shared_ptr<const sim::Model> Assemble(const sim::ProblemSpec& spec) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const sim::Rotor>> rotors;
  std::shared_ptr<const sim::Rotor> rotor;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& r : rotors)
      if (sim::RotorFits(*r, spec)) rotor = r;
  }
  if (!rotor) {
    rotor = sim::AssembleRotor(spec);
    std::lock_guard<std::mutex> lock(mutex);
    if (rotors.size() >= 8) rotors.erase(rotors.begin());  // bounded
    rotors.push_back(rotor);
  }
  return sim::AssembleModel(spec, rotor);
}

SampledRun Run(const sim::ProblemSpec& spec, sim::SampleRecorder* recorder) {
  SampledRun run;
  const std::shared_ptr<const sim::Model> model = Assemble(spec);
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
