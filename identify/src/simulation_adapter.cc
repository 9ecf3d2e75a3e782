#include "simulation_adapter.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "touchdown/identify/measured_data.h"
#include "touchdown/sim/yaml_reader.h"

namespace touchdown::identify::internal {

std::vector<std::string> ChannelNames(const sim::ProblemSpec& spec) {
  // The simulator's order (radial BBs, radial AMBs, axial AMBs, ABBs, speed).
  std::vector<std::string> c;
  for (const sim::BackupBearingSpec& b : spec.backup_bearings) {
    c.insert(c.end(), {b.name + ".x", b.name + ".y", b.name + ".force"});
    if (b.type == sim::BackupBearingSpec::Type::kRolling) c.push_back(b.name + ".inner_race_speed");
  }
  for (const sim::MagneticBearingSpec& a : spec.magnetic_bearings)
    if (a.type == sim::MagneticBearingSpec::Type::kRadial)
      c.insert(c.end(), {a.name + ".x", a.name + ".y"});
  for (const sim::MagneticBearingSpec& a : spec.magnetic_bearings)
    if (a.type == sim::MagneticBearingSpec::Type::kAxial) c.push_back(a.name + ".z");
  for (const sim::AxialBackupBearingSpec& b : spec.axial_backup_bearings) {
    c.insert(c.end(), {b.name + ".z", b.name + ".tilt", b.name + ".force"});
    for (int i = 1; i <= b.pads; ++i) c.push_back(b.name + ".pad" + std::to_string(i) + ".force");
  }
  c.push_back("rotor.speed");
  return c;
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
// Interim: the simulator streams its samples to DIR/timeseries.csv only; read them back.
MeasuredData RunToRecord(const sim::ProblemSpec& spec, sim::SimulationSummary* summary) {
  const std::shared_ptr<const sim::Model> model = sim::AssembleModel(spec);
  // Interim: the simulator streams its samples to DIR/timeseries.csv only; read them back.
  char dir_template[] = "/tmp/touchdown_identify_XXXXXX";
  const char* dir = mkdtemp(dir_template);
  TD_CHECK(dir != nullptr, "mkdtemp failed");
  sim::SimulateOptions options;
  options.output_dir = dir;
  options.write_summary = false;
  options.stop_when_rotor_stopped = false;
  *summary = sim::Simulate(*model, options);
  const std::string csv = std::string(dir) + "/timeseries.csv";
  MeasuredData d;
  if (std::filesystem::exists(csv) && std::filesystem::file_size(csv) > 0) {
    std::ifstream f(csv);
    std::ostringstream s;
    s << f.rdbuf();
    try {
      d = ParseMeasuredData(s.str(), csv);
    } catch (const sim::InputError&) {
      d = MeasuredData{};  // fewer than 4 rows: nothing usable
    }
  }
  std::filesystem::remove_all(dir);
  return d;
}
}  // namespace

SampledRun SimulateAll(const sim::ProblemSpec& spec, std::vector<std::string>* channels) {
  SampledRun run;
  const MeasuredData d = RunToRecord(spec, &run.summary);
  *channels = d.channels;
  run.time = d.time;
  run.columns = d.columns;
  return run;
}

SampledRun SimulateAt(const sim::ProblemSpec& spec, const std::vector<double>& times,
                      const std::vector<std::string>& channels) {
  SampledRun run;
  const MeasuredData d = RunToRecord(spec, &run.summary);
  run.columns.assign(channels.size(), {});
  if (d.time.empty()) return run;
  std::vector<int> col;
  for (const std::string& c : channels) {
    const int i = d.Find(c);
    TD_CHECK(i >= 0, "channel " + c + " not in the simulated record");
    col.push_back(i);
  }
  // Times on the output grid are found exactly (written with round-trip precision).
  size_t row = 0;
  for (double t : times) {
    while (row < d.time.size() && d.time[row] < t - 1e-9 * std::max(1.0, std::abs(t))) ++row;
    if (row >= d.time.size()) break;
    TD_CHECK(std::abs(d.time[row] - t) <= 1e-9 * std::max(1.0, std::abs(t)),
             "sample time off the output grid");
    run.time.push_back(t);
    for (size_t c = 0; c < channels.size(); ++c) run.columns[c].push_back(d.columns[col[c]][row]);
  }
  return run;
}

}  // namespace touchdown::identify::internal
