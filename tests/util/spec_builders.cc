#include "util/spec_builders.h"

#include <filesystem>
#include <fstream>
#include <numbers>

#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"
#include "touchdown/sim/timeseries_writer.h"

namespace touchdown::testing {

std::string SpinDownProblemYaml(double duration, int sample_rate) {
  std::string yaml = R"(name: spin-down
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 0.2, od: 0.05, elements: 4}
  disks:
    disk: {at: 0.1, mass: 5, Ip: 0.01, Id: 0.006}
  reduction: {modes: 1, static_correction: false}
magnetic_bearings:
  AMB1: {type: radial, at: 0.05, stiffness: 1e6, damping: 1e3}
  AMB2: {type: radial, at: 0.15, stiffness: 1e6, damping: 1e3}
  AAMB: {type: axial, at: 0.2, stiffness: 1e6, damping: 2e3}
axial_backup_bearings:
  ABB: {at: 0.0, side: -z, radius: 0.03, airgap: 0.1e-3, stiffness: 1e6, damping: 2e3,
        friction: 0.2, pads: 3}
loads:
  gravity: [0, 0, -9.81]
speed_rpm: 150
drop: {time: 0.001, fail: [AAMB], decay: 0, drive: off}
simulation: {duration: DURATION, sample_rate: RATE, rtol: 1e-6, atol: 1e-9}
metrics: {window: 0}
)";
  auto put = [&yaml](const std::string& key, const std::string& value) {
    yaml.replace(yaml.find(key), key.size(), value);
  };
  put("DURATION", touchdown::FormatNumber(duration));
  put("RATE", std::to_string(sample_rate));
  return yaml;
}

double SpinDownMass() {
  const double shaft = 0.2 * M_PI * 0.025 * 0.025 * 7810;
  return shaft + 5.0;
}

double SpinDownIp() {
  const double shaft = 0.2 * M_PI * 0.025 * 0.025 * 7810;
  return 0.5 * shaft * 0.025 * 0.025 + 0.01;
}

sim::MaterialSpec Steel() { return {211e9, 81.2e9, 7810}; }

sim::ProblemSpec UniformShaft(double length, double od, int elements,
                              const sim::MaterialSpec& material, double id) {
  sim::ProblemSpec p;
  p.name = "uniform";
  p.rotor.material = material;
  sim::ShaftSectionSpec s;
  s.length = length;
  s.od = od;
  s.id = id;
  s.elements = elements;
  s.material = material;
  p.rotor.shaft.push_back(s);
  p.drop.fail_all = false;
  return p;
}

void AddSupport(sim::ProblemSpec* p, const std::string& name, double at, double k, double c) {
  sim::SupportSpec s;
  s.name = name;
  s.at = at;
  s.kxx = s.kyy = k;
  s.cxx = s.cyy = c;
  p->supports.push_back(s);
}

void AddDisk(sim::ProblemSpec* p, const std::string& name, double at, double mass, double Ip,
             double Id) {
  sim::DiskSpec d;
  d.name = name;
  d.at = at;
  d.mass = mass;
  d.Ip = Ip;
  d.Id = Id;
  p->rotor.disks.push_back(d);
}

namespace {
void AddSteelDisk(sim::ProblemSpec* p, const std::string& name, double at, double od) {
  const double id = 0.05, w = 0.07, rho = 7810;
  const double m = rho * std::numbers::pi / 4 * (od * od - id * id) * w;
  AddDisk(p, name, at, m, m / 8 * (od * od + id * id),
          m / 16 * (od * od + id * id) + m * w * w / 12);
}
}  // namespace

sim::ProblemSpec FriswellTwoDisk(int elements) {
  sim::ProblemSpec p = UniformShaft(1.5, 0.05, elements);
  AddSteelDisk(&p, "D1", 0.5, 0.28);
  AddSteelDisk(&p, "D2", 1.0, 0.35);
  AddSupport(&p, "S1", 0.0, 1e6);
  AddSupport(&p, "S2", 1.5, 1e6);
  return p;
}

std::string ShortRotorYaml(const std::string& rotor_extra) {
  return R"(name: short-rotor
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 0.05, od: 0.1, elements: 1}
    - {length: 0.05, od: 0.1, elements: 1}
    - {length: 0.3, od: 0.1, elements: 6}
    - {length: 0.05, od: 0.1, elements: 1}
    - {length: 0.05, od: 0.1, elements: 1}
  disks:
    D: {at: 0.25, mass: 20, Ip: 0.2, Id: 0.12}
  reduction: {modes: 6}
)" + rotor_extra;
}

std::string AxialShortRotorYaml() {
  return ShortRotorYaml() + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
  AAMB: {type: axial, at: 0.4, stiffness: 1e6, damping: 2e3}
axial_backup_bearings:
  ABB: {at: 0.05, side: +z, radius: 0.08, airgap: 0.2e-3, stiffness: 1e8, damping: 2e4,
        friction: 0.2, pads: 0}
loads:
  gravity: [0, 0, 0]
  axial_force: 2000
speed_rpm: 3000
drop: {time: 0.01, fail: [AAMB], decay: 0, drive: off}
simulation: {duration: 3.0, sample_rate: 2000, rtol: 1e-7, atol: 1e-11}
metrics: {window: all}
)";
}

std::string ShortRotorDrop() {
  return ShortRotorYaml("  damping: {modal_ratio: 0.01}\n") + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
backup_bearings:
  BB1: {type: sliding, at: 0.05, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 1e8, damping: 1e3}, friction: 0.1}
  BB2: {type: sliding, at: 0.45, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 1e8, damping: 1e3}, friction: 0.1}
loads:
  gravity: [0, -9.81, 0]
speed_rpm: 0
drop: {time: 0.01, fail: [AMB1, AMB2], decay: 0}
simulation: {duration: 0.05, sample_rate: 200000, rtol: 1e-8, atol: 1e-12}
metrics: {window: 0.01}
)";
}

std::shared_ptr<const sim::Model> AssembleFromYaml(const std::string& yaml,
                                                   const std::vector<std::string>& sets) {
  std::vector<touchdown::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(touchdown::ParseOverride(s));
  return sim::AssembleModel(sim::LoadProblemFromString(yaml, "<inline>", overrides));
}

sim::SimulationSummary RunDrop(const sim::Model& model, const std::string& output_dir) {
  if (output_dir.empty()) return sim::Simulate(model);
  sim::CsvSampleSink csv(output_dir);
  const sim::SimulationSummary s = sim::Simulate(model, {}, &csv);
  std::ofstream(std::filesystem::path(output_dir) / "summary.json") << s.ToJson() << "\n";
  return s;
}

sim::SimulationSummary RunDrop(const std::string& yaml, const std::vector<std::string>& sets,
                               const std::string& output_dir) {
  return RunDrop(*AssembleFromYaml(yaml, sets), output_dir);
}

}  // namespace touchdown::testing
